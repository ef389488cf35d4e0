#include "common/yaml_archive.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/units.hpp"

namespace hil::config {
namespace {

struct Wheel {
  double radius = 0.05;
  int spokes = 5;

  template <class A>
  void describe(A& a) {
    a.field("radius", radius, "m", "");
    a.field("spokes", spokes, "", "");
  }
};

enum class Colour { Red, Green, Blue };
constexpr std::string_view kColours[] = {"red", "green", "blue"};

// "NAME@VERSION", a value with its own syntax.
struct Tagged {
  std::string name, version;
  static std::string fromText(const std::string& s, Tagged& out) {
    const auto at = s.find('@');
    if (at == std::string::npos) return "expected NAME@VERSION";
    out = {s.substr(0, at), s.substr(at + 1)};
    return "";
  }
  std::string toText() const { return name + "@" + version; }
};

struct Peg {
  Eigen::Vector2d xy{0.0, 0.0};
  int id = 9;
};

struct Cart {
  std::string name = "cart";
  bool braked = false;
  SimTime timeout = SimTime::ms(100);
  double heading = 0.5 * kPi;
  double width = 1.0, depth = 2.0;
  Eigen::Vector2d at{0.0, 0.0};
  Colour colour = Colour::Red;
  Tagged tagged;
  Wheel front;
  std::vector<Wheel> spares;
  std::vector<Peg> pegs;
  std::uint64_t serial = 0;
  bool colour_given = false;

  template <class A>
  void describe(A& a) {
    a.field("name", name, "", "");
    a.field("braked", braked, "", "");
    a.field("timeout", timeout, "", "");
    a.degrees("heading_deg", heading, "");
    a.pair("size", width, depth, "m", "");
    a.field("at", at, "m", "");
    if (a.choice("colour", colour, kColours, "")) colour_given = true;
    a.field("tagged", tagged, "", "");
    a.section("front", front, "");
    a.list("spares", spares, "");
    a.points("pegs", pegs, &Peg::xy, "m", "");
    a.field("serial", serial, "", "");
  }
};

std::string errorOf(const std::string& yaml) {
  try {
    Cart c;
    YamlArchive::parse(yaml, "c.yaml").read(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Cart read(const std::string& yaml) {
  Cart c;
  YamlArchive::parse(yaml, "c.yaml").read(c);
  return c;
}

TEST(YamlArchive, ReadsEveryKindOfFieldAndLeavesAbsentOnesAlone) {
  const Cart c = read("name: trolley\nbraked: true\ntimeout: 1.5 s\nheading_deg: 0\nsize: [3, 4]\nat: [1, -2]\n"
                      "colour: blue\ntagged: hub@2\nfront: {spokes: 7}\nserial: 12\n");
  EXPECT_EQ(c.name, "trolley");
  EXPECT_TRUE(c.braked);
  EXPECT_EQ(c.timeout, SimTime::ms(1500));
  EXPECT_EQ(c.heading, 0.0);
  EXPECT_EQ(c.width, 3.0);
  EXPECT_EQ(c.depth, 4.0);
  EXPECT_EQ(c.at, Eigen::Vector2d(1, -2));
  EXPECT_EQ(c.colour, Colour::Blue);
  EXPECT_TRUE(c.colour_given);
  EXPECT_EQ(c.tagged.version, "2");
  EXPECT_EQ(c.front.spokes, 7);
  EXPECT_EQ(c.front.radius, 0.05);  // absent in the section: the default
  EXPECT_EQ(c.serial, 12u);
  const Cart d = read("{}");
  EXPECT_EQ(d.name, "cart");
  EXPECT_FALSE(d.colour_given);
  EXPECT_EQ(d.heading, 0.5 * kPi);
}

TEST(YamlArchive, DegreesAreStoredInRadians) {
  EXPECT_NEAR(read("heading_deg: 30\n").heading, kPi / 6, 1e-15);
  EXPECT_NE(errorOf("heading_deg: north\n").find("c.yaml:1:14: heading_deg: expected a number, got 'north'"),
            std::string::npos);
}

TEST(YamlArchive, DurationsNeedTheirUnit) {
  EXPECT_EQ(read("timeout: 250 us\n").timeout, SimTime::us(250));
  EXPECT_EQ(read("timeout: 2 min\n").timeout, SimTime::s(120));
  EXPECT_NE(errorOf("timeout: 100\n").find("c.yaml:1:10: timeout: expected a duration with its unit"), std::string::npos);
  EXPECT_NE(errorOf("timeout: 1 h\n").find("got '1 h'"), std::string::npos);
}

TEST(YamlArchive, ListsReplaceTheDefaultsAndNameTheirElements) {
  Cart c;
  c.spares = {Wheel{}, Wheel{}, Wheel{}};
  YamlArchive::parse("spares: [{radius: 0.1}, {spokes: 3}]\n", "c.yaml").read(c);
  ASSERT_EQ(c.spares.size(), 2u);
  EXPECT_EQ(c.spares[0].radius, 0.1);
  EXPECT_EQ(c.spares[1].spokes, 3);
  EXPECT_EQ(c.spares[1].radius, 0.05);
  EXPECT_NE(errorOf("spares: [{radius: 1}, {spokes: x}]\n").find("c.yaml:1:32: spares[1].spokes: expected an integer, got 'x'"),
            std::string::npos);
  EXPECT_NE(errorOf("spares: {radius: 1}\n").find("spares: expected a list"), std::string::npos);
  EXPECT_NE(errorOf("spares: [7]\n").find("spares[0]: expected a map of keys"), std::string::npos);
}

TEST(YamlArchive, PointsFillOneMemberOfEachItem) {
  const Cart c = read("pegs: [[1, 2], [3, 4]]\n");
  ASSERT_EQ(c.pegs.size(), 2u);
  EXPECT_EQ(c.pegs[1].xy, Eigen::Vector2d(3, 4));
  EXPECT_EQ(c.pegs[1].id, 9);
  EXPECT_EQ(errorOf("pegs: [[1, 2], [3]]\n"), "c.yaml:1:16: pegs[1]: expected [x, y]");
  EXPECT_EQ(errorOf("pegs: 5\n"), "c.yaml:1:7: pegs: expected a list of [x, y]");
}

TEST(YamlArchive, AnUnknownKeyListsTheKnownOnes) {
  EXPECT_EQ(errorOf("front:\n  spoks: 3\n"), "c.yaml:2:3: front.spoks: unknown key (expected one of: radius, spokes)");
  EXPECT_NE(errorOf("colour: red\nwheels: 4\n").find("c.yaml:2:1: wheels: unknown key (expected one of: name, braked"),
            std::string::npos);
}

TEST(YamlArchive, AWrongTypeNamesTheValue) {
  EXPECT_EQ(errorOf("braked: maybe\n"), "c.yaml:1:9: braked: expected true or false, got 'maybe'");
  EXPECT_EQ(errorOf("at: [1]\n"), "c.yaml:1:5: at: expected [x, y]");
  EXPECT_EQ(errorOf("size: [a, 1]\n"), "c.yaml:1:7: size: expected two numbers [x, y]");
  EXPECT_EQ(errorOf("serial: -3\n"), "c.yaml:1:9: serial: expected a non-negative integer, got '-3'");
  EXPECT_EQ(errorOf("front: 3\n"), "c.yaml:1:8: front: expected a map of keys");
  EXPECT_EQ(errorOf("name: [a]\n"), "c.yaml:1:7: name: expected a string");
  EXPECT_EQ(errorOf("front: {radius: .inf}\n"), "c.yaml:1:17: front.radius: must be finite");
}

TEST(YamlArchive, NamesAreCheckedAgainstTheirList) {
  EXPECT_EQ(errorOf("colour: pink\n"), "c.yaml:1:9: colour: unknown value 'pink' (expected one of: red, green, blue)");
  EXPECT_EQ(errorOf("tagged: hub\n"), "c.yaml:1:9: tagged: expected NAME@VERSION");
}

TEST(YamlArchive, ADuplicateKeyOrAKeyThatIsNoNameIsRefused) {
  EXPECT_EQ(errorOf("name: a\nbraked: true\nname: b\n"), "c.yaml:3:1: name: given twice (only one would count)");
  EXPECT_EQ(errorOf("front: {spokes: 1, spokes: 2}\n"), "c.yaml:1:20: front.spokes: given twice (only one would count)");
  EXPECT_EQ(errorOf("? [a, b]\n: 1\n"), "c.yaml:1:3: (key): keys must be plain names");
  EXPECT_EQ(errorOf("name: [1\n").rfind("c.yaml:", 0), 0u);  // a syntax error, at its place
}

TEST(YamlArchive, ErrorsCarryTheirPlaceAndKeyAsData) {
  try {
    read("\nfront: {radius: x}\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().file, "c.yaml");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 17);
    EXPECT_EQ(e.key(), "front.radius");
    EXPECT_EQ(e.reason(), "expected a number, got 'x'");
  }
}

struct Rule {
  std::string target;
  int count = 0;
  template <class A>
  void describe(A& a) {
    a.field("target", target, "", "");
    a.required("target");
    a.field("count", count, "", "");
  }
};

struct Rules {
  Rule first;
  std::vector<Rule> more;
  template <class A>
  void describe(A& a) {
    a.section("first", first, "");
    a.list("more", more, "");
  }
};

TEST(YamlArchive, RequiredKeysAreRequiredWhereTheirSectionIsGiven) {
  Rules r;
  EXPECT_NO_THROW(YamlArchive::parse("{}", "r.yaml").read(r));  // no section, nothing required
  try {
    YamlArchive::parse("more:\n  - {count: 2}\n", "r.yaml").read(r);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "r.yaml:2:5: more[0].target: missing: this key is required");
  }
}

TEST(YamlArchive, MarksPlaceAValidationErrorWhereItsValueWasSet) {
  const auto marks = std::make_shared<Marks>();
  Cart c;
  YamlArchive::parse("name: x\nfront:\n  radius: -1\n", "base.yaml", marks).read(c);
  YamlArchive::parse("braked: true\nfront: {spokes: 2}\n", "child.yaml", marks).read(c);
  const auto failing = [](const char* key) {
    return [key] { throw ConfigError(key, "must be > 0"); };
  };
  try {
    marks->validate("child.yaml", failing("front.radius"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "base.yaml:3:11: front.radius: must be > 0");  // set in the base, not the child
  }
  try {
    marks->validate("child.yaml", failing("front.spokes.x"));  // the longest prefix that was set
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "child.yaml:2:17: front.spokes.x: must be > 0");
  }
  try {
    marks->validate("child.yaml", failing("serial"));  // never set: the file
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "child.yaml: serial: must be > 0");
  }
}

struct Seeds {
  std::vector<std::uint64_t> list;
  template <class A>
  void describe(A& a) {
    a.custom("seeds", "", [&](YamlArchive& v) {
      if (v.isMap()) list = {42};
      else a.field("seeds", list, "", "");
    });
  }
};

TEST(YamlArchive, CustomValuesReadTheirOwnShape) {
  Seeds s;
  YamlArchive::parse("seeds: [3, 4]\n", "s.yaml").read(s);
  EXPECT_EQ(s.list, (std::vector<std::uint64_t>{3, 4}));
  YamlArchive::parse("seeds: {any: thing}\n", "s.yaml").read(s);
  EXPECT_EQ(s.list, (std::vector<std::uint64_t>{42}));
  const YamlArchive doc = YamlArchive::parse("a: [{x: 1, y: two}]\n", "f.yaml");
  EXPECT_EQ(doc.at("a").flow(), "[{x: 1, y: two}]");
  ASSERT_EQ(doc.entries().size(), 1u);
  EXPECT_EQ(doc.entries()[0].key, "a");
}

TEST(YamlArchive, ParsesDurations) {
  SimTime t;
  EXPECT_TRUE(parseDuration("1.5 min", t));
  EXPECT_EQ(t, SimTime::s(90));
  EXPECT_TRUE(parseDuration("0.5 ms", t));
  EXPECT_EQ(t, SimTime::us(500));
  EXPECT_FALSE(parseDuration("5", t));
  EXPECT_FALSE(parseDuration("5 s extra", t));
}

}  // namespace
}  // namespace hil::config
