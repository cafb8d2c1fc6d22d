# The run's one-page report (`sfnn-bench report RUN_DIR`): the run's tables, plots, filmstrips,
# trials and provenance in one self-contained HTML file. cmark-gfm (GitHub's CommonMark, with its
# table extension) turns the run's Markdown reports into HTML; nothing else here parses Markdown.
find_library(SFNN_CMARK_GFM cmark-gfm REQUIRED)
find_library(SFNN_CMARK_GFM_EXTENSIONS cmark-gfm-extensions REQUIRED)
sfnn_library(report
  SOURCES
    data_uri.cc
    html_report.cc
    markdown.cc
    trial_table.cc
  PUBLIC_DEPS sfnn::study
  PRIVATE_DEPS ${SFNN_CMARK_GFM_EXTENSIONS} ${SFNN_CMARK_GFM})
