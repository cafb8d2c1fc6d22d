#include "core/config.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/error_matchers.h"

namespace sfnn {
namespace {

using test::error_of;

ConfigNode parse(const std::string& text) { return ConfigNode::parse_string(text, "test.yaml"); }

TEST(Config, ReadsTypedValues) {
  const ConfigNode root = parse("a: 1.5\nb: 3\nc: true\nd: hello\ne: [1, 2, 3]\n");
  const MapReader map(root);
  EXPECT_DOUBLE_EQ(map.number("a", NumberRule::positive("metres")), 1.5);
  EXPECT_EQ(map.integer("b", NumberRule::positive_integer()), 3);
  EXPECT_TRUE(map.boolean("c"));
  EXPECT_EQ(map.string("d"), "hello");
  EXPECT_EQ(map.vec3("e"), Vec3(1, 2, 3));
  EXPECT_NO_THROW(map.finish());
}

TEST(Config, NonNumericValueNamesFileLineKeyAndExpectation) {
  const ConfigNode root = parse("scene:\n  tunnel:\n    width: wide\n");
  const MapReader scene(MapReader(root).get("scene"));
  const MapReader tunnel(scene.get("tunnel"));
  EXPECT_EQ(error_of([&] { tunnel.number("width", NumberRule::positive("metres")); }),
            "test.yaml:3:12: key 'scene.tunnel.width': expected a positive number in metres, "
            "got \"wide\"");
}

TEST(Config, OutOfRangeValueShowsTheNumber) {
  const MapReader map(parse("width: -3\n"));
  EXPECT_EQ(error_of([&] { map.number("width", NumberRule::positive("metres")); }),
            "test.yaml:1:8: key 'width': expected a positive number in metres, got -3");
  const MapReader angle(parse("tilt: 12\n"));
  EXPECT_EQ(error_of([&] { angle.number("tilt", NumberRule::between(0, 5, "degrees")); }),
            "test.yaml:1:7: key 'tilt': expected a number from 0 to 5 in degrees, got 12");
}

TEST(Config, QuotedNumberIsAString) {
  const MapReader map(parse("width: \"1.5\"\n"));
  EXPECT_EQ(error_of([&] { map.number("width", NumberRule::any()); }),
            "test.yaml:1:8: key 'width': expected a number, got \"1.5\"");
}

TEST(Config, WrongTypes) {
  const MapReader map(parse("a: [1, 2]\nb: {x: 1}\nc: yes\nd:\n"));
  EXPECT_EQ(error_of([&] { map.number("a", NumberRule::any()); }),
            "test.yaml:1:4: key 'a': expected a number, got [1, 2]");
  EXPECT_EQ(error_of([&] { map.string("b"); }),
            "test.yaml:2:4: key 'b': expected a string, got a map");
  EXPECT_EQ(error_of([&] { map.boolean("c"); }),
            "test.yaml:3:4: key 'c': expected true or false, got \"yes\"");
  EXPECT_EQ(error_of([&] { map.number("d", NumberRule::any()); }),
            "test.yaml:4:1: key 'd': expected a number, got nothing");
  EXPECT_EQ(error_of([&] { map.vec3("a"); }),
            "test.yaml:1:4: key 'a': expected a list of 3 numbers, got 2");
}

TEST(Config, IntegerRejectsFraction) {
  const MapReader map(parse("n: 2.5\n"));
  EXPECT_EQ(error_of([&] { map.integer("n", NumberRule::positive_integer("plates")); }),
            "test.yaml:1:4: key 'n': expected a positive integer (plates), got 2.5");
}

// Past 9e15 a YAML number no longer holds every integer: the limit is said, not just the rule.
TEST(Config, AnIntegerPast9e15SaysTheLimit) {
  const MapReader map(parse("seed: 9007199254740991\nok: 9000000000000000\n"));
  EXPECT_EQ(error_of([&] { map.integer("seed", NumberRule::non_negative_integer("a seed")); }),
            "test.yaml:1:7: key 'seed': expected an integer >= 0 (a seed), at most 9e15 in size, "
            "got 9007199254740991");
  EXPECT_EQ(map.integer("ok", NumberRule::non_negative_integer("a seed")), 9000000000000000);
}

TEST(Config, MissingRequiredKey) {
  const ConfigNode root = parse("tunnel:\n  height: 1.5\n");
  const MapReader tunnel(MapReader(root).get("tunnel"));
  EXPECT_EQ(error_of([&] { tunnel.number("width", NumberRule::positive("metres")); }),
            "test.yaml:2:3: missing required key 'tunnel.width' (expected a positive number in "
            "metres)");
}

TEST(Config, UnknownKeyListsTheKnownOnes) {
  const ConfigNode root = parse("width: 1\nwidht: 2\n");
  const MapReader map(root);
  map.number("width", NumberRule::any());
  map.number_or("height", NumberRule::any(), 1.0);
  EXPECT_EQ(error_of([&] { map.finish(); }),
            "test.yaml:2:1: unknown key 'widht' (expected one of: height, width)");
}

TEST(Config, DuplicateKeyIsAnError) {
  EXPECT_EQ(error_of([&] { MapReader map(parse("a: 1\nb: 2\na: 3\n")); }),
            "test.yaml:3:1: duplicate key 'a'");
}

TEST(Config, ChoiceListsOptions) {
  const MapReader map(parse("model: fancy\n"));
  EXPECT_EQ(error_of([&] {
              map.choice("model", {"none", "structured_light"});
            }),
            "test.yaml:1:8: key 'model': expected one of none, structured_light, got \"fancy\"");
}

TEST(Config, SequencePathsInMessages) {
  const ConfigNode root = parse("plates:\n  - {x: 1}\n  - {x: oops}\n");
  const auto plates = MapReader(root).get("plates").elements();
  ASSERT_EQ(plates.size(), 2u);
  EXPECT_EQ(error_of([&] { MapReader(plates[1]).number("x", NumberRule::any("metres")); }),
            "test.yaml:3:9: key 'plates[1].x': expected a number in metres, got \"oops\"");
}

TEST(Config, SyntaxErrorHasPosition) {
  const std::string message = error_of([] { parse("a: [1, 2\nb: 3\n"); });
  EXPECT_EQ(message.rfind("test.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(Config, MissingFileIsMissingInput) {
  try {
    ConfigNode::parse_file("/nonexistent/scene.yaml");
    FAIL() << "expected an error";
  } catch (const MissingInputError& e) {
    EXPECT_EQ(std::string(e.what()), "config file '/nonexistent/scene.yaml' does not exist");
    EXPECT_EQ(e.code(), ExitCode::kNoInput);
  }
}

TEST(Config, FileNamedByAKeyIsResolvedAgainstTheConfigAndMustExist) {
  const std::string scene = std::string(SFNN_SOURCE_DIR) + "/scenes/lab_c_mesh.yaml";
  const MapReader map(ConfigNode::parse_string(
      "mesh: meshes/lab_c.ply\nmissing: meshes/nope.ply\nfolder: meshes\n", scene));
  EXPECT_EQ(map.file("mesh", "mesh file"),
            std::string(SFNN_SOURCE_DIR) + "/scenes/meshes/lab_c.ply");
  EXPECT_EQ(map.file_or("absent", "mesh file"), "");
  try {
    map.file("missing", "mesh file");
    FAIL() << "expected an error";
  } catch (const MissingInputError& e) {
    EXPECT_EQ(std::string(e.what()), scene + ":2:10: key 'missing': mesh file '" + SFNN_SOURCE_DIR +
                                         "/scenes/meshes/nope.ply' does not exist");
  }
  EXPECT_EQ(error_of([&] { map.file_or("folder", "mesh file"); }),
            scene + ":3:9: key 'folder': mesh file '" + SFNN_SOURCE_DIR +
                "/scenes/meshes' is a folder, not a file");
}

TEST(Config, OneDocumentPerFileToldByItsMarkers) {
  EXPECT_EQ(error_of([] { parse("a: 1\n---\nb: 2\n"); }),
            "test.yaml:2: a second YAML document; a config file holds one (no '---' after it)");
  EXPECT_EQ(error_of([] { parse("a: 1\n...\n# done\nb: 2\n"); }).rfind("test.yaml:4: a second", 0),
            0u);
  // A leading marker, a directive, comments, a closing '...' and an indented '---' in a block
  // scalar are all one document.
  EXPECT_EQ(MapReader(parse("%YAML 1.2\n# c\n---\na: 1\n...\n")).string("a"), "1");
  EXPECT_EQ(MapReader(parse("a: |\n  ---\n  text\n")).string("a"), "---\ntext\n");
  // Found by the config fuzzer: yaml-cpp 0.7's LoadAll never returned on a document starting
  // with ','; it is one (empty) document now, refused by whoever wanted a map.
  EXPECT_EQ(parse(", 0.11]\n").kind(), ConfigNode::Kind::kNull);
}

TEST(Config, UnitVector) {
  const MapReader map(parse("n: [0, 0.6, 0.8]\nm: [0, 0, 2]\n"));
  EXPECT_TRUE(map.unit_vec3("n").isApprox(Vec3(0, 0.6, 0.8)));
  EXPECT_EQ(error_of([&] { map.unit_vec3("m"); }),
            "test.yaml:2:4: key 'm': expected a unit vector, got one of length 2");
}

TEST(Config, SectionIsTheOnlyTopLevelKey) {
  EXPECT_EQ(MapReader(read_section(parse("scene: {name: a}\n"), "scene")).string("name"), "a");
  EXPECT_EQ(error_of([] { read_section(parse("scene: {name: a}\nextra: 1\n"), "scene"); }),
            "test.yaml:2:1: unknown key 'extra' (expected one of: scene)");
  EXPECT_EQ(error_of([] { read_section(parse("camera: {}\n"), "scene"); }),
            "test.yaml:1:1: missing required key 'scene' (expected a map)");
  EXPECT_NO_THROW(read_section(parse("camera: {}\nX_WC: {}\n"), "camera", {"X_WC"}));
}

TEST(Config, Vec3Argument) {
  EXPECT_EQ(parse_vec3_argument("--eye", "1,-2.5,3e-1"), Vec3(1, -2.5, 0.3));
  EXPECT_EQ(error_of([] { parse_vec3_argument("--eye", "1,2"); }),
            "--eye: expected X,Y,Z (three numbers in metres), got \"1,2\"");
  EXPECT_EQ(error_of([] { parse_vec3_argument("--eye", "1,a,2"); }),
            "--eye: expected X,Y,Z (three numbers in metres), got \"1,a,2\"");
}

// A run config's `set:` over a scenario: the reader sees the given values where the keys are,
// whether the file has them or not, and a message about one names where it was given.
ConfigNode with_set(const std::string& file_text, const std::string& set_text) {
  const ConfigNode set = ConfigNode::parse_string(set_text, "run.yaml");
  return parse(file_text).with_overrides(read_overrides(MapReader(set).get("set")));
}

TEST(ConfigOverrides, ReplaceAKeyOrAddOneInsideAbsentMaps) {
  const ConfigNode root =
      with_set("s:\n  dq: 10\n  keep: 1\n", "set: {s.dq: 5, s.safety.margin: 0.2}\n");
  const MapReader s(MapReader(root).get("s"));
  EXPECT_EQ(s.number("dq", NumberRule::any()), 5);
  EXPECT_EQ(s.number("keep", NumberRule::any()), 1);
  const MapReader safety(s.get("safety"));
  EXPECT_EQ(safety.number("margin", NumberRule::any()), 0.2);
  EXPECT_NO_THROW(safety.finish());
  EXPECT_NO_THROW(s.finish());
  // A whole list or map is one value.
  const ConfigNode boxes = with_set("s: {boxes: [1, 2]}\n", "set: {s.boxes: [3]}\n");
  EXPECT_EQ(MapReader(MapReader(boxes).get("s")).numbers("boxes", NumberRule::any()),
            std::vector<double>{3});
  // An empty map in the file ("safety:") takes the keys given inside it.
  const ConfigNode empty = with_set("s:\n  safety:\n", "set: {s.safety.margin: 1}\n");
  EXPECT_EQ(MapReader(MapReader(MapReader(empty).get("s")).get("safety"))
                .number("margin", NumberRule::any()),
            1);
}

TEST(ConfigOverrides, MessagesNameWhereTheValueWasGiven) {
  const ConfigNode root = with_set("s:\n  dq: 10\n", "set:\n  s.dq: 500\n");
  const MapReader s(MapReader(root).get("s"));
  EXPECT_EQ(error_of([&] { s.number("dq", NumberRule::between(0.1, 90, "degrees")); }),
            "run.yaml:2:9: key 's.dq': expected a number from 0.1 to 90 in degrees, got 500");
  // A key no reader knows is refused at the override, like one in the file.
  const ConfigNode typo = with_set("s:\n  dq: 10\n", "set:\n  s.safty.margin: 1\n");
  const MapReader t(MapReader(typo).get("s"));
  t.number("dq", NumberRule::any());
  EXPECT_EQ(error_of([&] { t.finish(); }),
            "run.yaml:2:19: unknown key 's.safty' (expected one of: dq)");
}

TEST(ConfigOverrides, PathsAreDottedKeysGivenOnce) {
  EXPECT_EQ(error_of([] { with_set("a: 1\n", "set: {a..b: 1}\n"); }),
            "run.yaml:1:13: key 'set.a..b': 'a..b' is not a key path: expected map keys joined "
            "by '.', such as exploration.delta_q_deg");
  EXPECT_NE(error_of([] { with_set("a: 1\n", "set: {\"a[0]\": 1}\n"); }).find("not a key path"),
            std::string::npos);
  EXPECT_EQ(error_of([] { with_set("a: 1\n", "set: {a.b: 1, a.b.c: 2}\n"); }),
            "run.yaml:1:22: key 'set.a.b.c': 'a.b.c' overlaps 'a.b', given before: give each key "
            "once, and not inside another");
  EXPECT_NE(error_of([] { with_set("a: 1\n", "set: [a, 1]\n"); }).find("expected a map"),
            std::string::npos);
}

}  // namespace
}  // namespace sfnn
