"""The report of a run, opened in a real browser: Debian's Chromium, headless, driven by
Selenium through chromedriver. The run is the reference Table II (results/table2), copied, so
the page checked is the one the README links.

  report_browser_test.py SFNN_BENCH [--screenshot FILE]
"""
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = None
SCREENSHOT = None


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1400,1000"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


CELL = re.compile(r"^(\d+(?:\.\d)?) \((\d+(?:\.\d)?)\), found (\d+)/(\d+)$")


class ReportInABrowser(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="sfnn_report_")
        cls.run_dir = os.path.join(cls.tmp, "table2")
        shutil.copytree(os.path.join(ROOT, "results", "table2"), cls.run_dir)
        for stale in ("report.html",):
            if os.path.exists(os.path.join(cls.run_dir, stale)):
                os.remove(os.path.join(cls.run_dir, stale))
        subprocess.run([CLI, "-q", "report", cls.run_dir], check=True)
        cls.page = os.path.join(cls.run_dir, "report.html")
        # Nothing beside it: the page alone, in a folder of its own.
        cls.alone = os.path.join(cls.tmp, "alone")
        os.makedirs(cls.alone)
        shutil.copy(cls.page, cls.alone)
        cls.driver = browser()
        cls.driver.get("file://" + os.path.join(cls.alone, "report.html"))
        if SCREENSHOT:
            cls.driver.save_screenshot(SCREENSHOT)

    @classmethod
    def tearDownClass(cls):
        cls.driver.quit()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_the_page_loads_with_no_console_error(self):
        self.assertIn("Table II", self.driver.title)
        errors = [e for e in self.driver.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]
        self.assertEqual(errors, [])

    def test_every_image_decodes(self):
        images = self.driver.find_elements(By.TAG_NAME, "img")
        # scans, survival and timing plots and the four filmstrips of results/table2
        self.assertGreaterEqual(len(images), 7)
        for image in images:
            ok = self.driver.execute_script(
                "return arguments[0].complete && arguments[0].naturalWidth > 0 && "
                "arguments[0].naturalHeight > 0 && arguments[0].src.startsWith('data:image/png');",
                image)
            self.assertTrue(ok, image.get_attribute("alt"))

    def test_table_ii_in_the_page_equals_summary_csv(self):
        with open(os.path.join(self.run_dir, "summary.csv"), newline="") as f:
            summary = {(r["map"], r["strategy"]): r for r in csv.DictReader(f)}
        checked = 0
        for table in self.driver.find_elements(By.CSS_SELECTOR, "#table2 table"):
            heads = [th.text for th in table.find_elements(By.CSS_SELECTOR, "thead th")]
            if not heads or heads[0] != "strategy":
                continue  # the Wilcoxon table
            maps = [h.split(": ", 1)[1] for h in heads[1:]]
            for row in table.find_elements(By.CSS_SELECTOR, "tbody tr"):
                cells = [td.text for td in row.find_elements(By.TAG_NAME, "td")]
                if cells[0].endswith("(paper)"):
                    continue
                for label, text in zip(maps, cells[1:]):
                    match = CELL.match(text)
                    self.assertIsNotNone(match, text)
                    s = summary[(label, cells[0])]
                    self.assertAlmostEqual(float(match.group(1)), float(s["mean"]), delta=0.05001)
                    self.assertAlmostEqual(float(match.group(2)), float(s["sd"]), delta=0.05001)
                    self.assertEqual(int(match.group(3)), int(s["found"]))
                    self.assertEqual(int(match.group(4)), int(s["n"]))
                    checked += 1
        self.assertEqual(checked, len(summary))  # every row of summary.csv is in the page

    def test_sorting_the_trials_by_scans_orders_them(self):
        table = self.driver.find_element(By.ID, "trials")
        heads = table.find_elements(By.CSS_SELECTOR, "thead th")
        column = [h.text for h in heads].index("scans")

        def scans():  # the column as shown, read in one call (a call per cell took 20 s)
            return [int(text) for text in self.driver.execute_script(
                "return Array.from(arguments[0].querySelectorAll('tbody tr'),"
                " r => r.cells[arguments[1]].innerText);", table, column)]

        before = scans()
        with open(os.path.join(self.run_dir, "trials.csv"), newline="") as f:
            self.assertEqual(len(before), sum(1 for _ in csv.DictReader(f)))
        self.assertNotEqual(before, sorted(before))  # the run's order is not already sorted
        heads[column].click()
        self.assertEqual(scans(), sorted(before))
        heads[column].click()
        self.assertEqual(scans(), sorted(before, reverse=True))

    def test_a_trial_links_to_its_filmstrip(self):
        links = self.driver.find_elements(By.CSS_SELECTOR, "#trials a[href^='#filmstrip-']")
        self.assertEqual(len(links), 4)  # the four run.sh replays
        for link in links:
            target = link.get_attribute("href").split("#", 1)[1]
            figure = self.driver.find_element(By.ID, target)
            self.assertEqual(len(figure.find_elements(By.TAG_NAME, "img")), 1)

    def test_the_provenance_is_run_yaml(self):
        rows = {r.find_element(By.TAG_NAME, "th").text: r.find_element(By.TAG_NAME, "td").text
                for r in self.driver.find_elements(By.CSS_SELECTOR, "#provenance-table tr")}
        with open(os.path.join(self.run_dir, "run.yaml")) as f:
            text = f.read()
        commit = re.search(r"^  commit: (\S+)$", text, re.M).group(1)
        self.assertEqual(rows["commit"], commit)
        self.assertIn("embree", rows)


if __name__ == "__main__":
    CLI = sys.argv[1]
    args = sys.argv[2:]
    if args[:1] == ["--screenshot"]:
        SCREENSHOT = args[1]
        args = args[2:]
    unittest.main(argv=[sys.argv[0]] + args, verbosity=2)
