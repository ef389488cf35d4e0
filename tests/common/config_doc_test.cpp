#include "common/config_doc.hpp"

#include <gtest/gtest.h>

#include "common/units.hpp"

namespace hil::config {
namespace {

struct Leg {
  double radius = 0.025;
  template <class A>
  void describe(A& a) {
    a.field("radius", radius, "m", "leg radius");
    a.required("radius");
  }
};

struct Table {
  double mass = 12.5;
  SimTime settle = SimTime::ms(250);
  double tilt = degToRad(30.0);
  std::vector<Leg> legs;
  struct Top {
    bool glass = false;
    template <class A>
    void describe(A& a) {
      a.field("glass", glass, "", "a glass top");
    }
  } top;

  template <class A>
  void describe(A& a) {
    a.field("mass", mass, "kg", "its mass");
    a.field("settle", settle, "", "time to settle");
    a.degrees("tilt_deg", tilt, "its tilt");
    a.section("top", top, "the top");
    a.list("legs", legs, "its legs");
  }
};

std::vector<KeyDoc> rowsOf(Table t) {
  std::vector<KeyDoc> rows;
  DocArchive doc(rows);
  t.describe(doc);
  return rows;
}

TEST(ConfigDoc, ListsEveryKeyWithItsUnitDefaultAndDoc) {
  const std::vector<KeyDoc> rows = rowsOf(Table{});
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0].key, "mass");
  EXPECT_EQ(rows[0].unit, "kg");
  EXPECT_EQ(rows[0].fallback, "12.5");
  EXPECT_EQ(rows[1].fallback, "250 ms");
  EXPECT_EQ(rows[2].unit, "deg");
  EXPECT_EQ(rows[2].fallback, "30");
  EXPECT_TRUE(rows[3].section);
  EXPECT_EQ(rows[4].key, "top.glass");
  EXPECT_EQ(rows[5].fallback, "none");
  EXPECT_EQ(rows[6].key, "legs[].radius");
  EXPECT_EQ(rows[6].fallback, "required");
}

TEST(ConfigDoc, MakesOneMarkdownTablePerPrefix) {
  const std::string tables[] = {"", "legs[]"};
  const std::string md = markdownTables(rowsOf(Table{}), tables);
  EXPECT_NE(md.find("| `mass` | `12.5` | kg | its mass |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| **`top`** |  |  | the top |\n| `top.glass` | `false` |  | a glass top |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("#### `legs[]`: its legs\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `radius` | required | m | leg radius |\n"), std::string::npos) << md;
}

TEST(ConfigDoc, WritesNumbersAndDurationsAsAFileWould) {
  EXPECT_EQ(numberText(0.0027), "0.0027");
  EXPECT_EQ(numberText(200.0), "200");
  EXPECT_EQ(numberText(-9.6), "-9.6");
  EXPECT_EQ(durationText(SimTime::s(300)), "300 s");
  EXPECT_EQ(durationText(SimTime::us(1500)), "1500 us");
  EXPECT_EQ(durationText(SimTime::ms(20)), "20 ms");
}

}  // namespace
}  // namespace hil::config
