#include <catch2/catch.hpp>
#include <cstdint>
#include <map>
#include <string>

#include "travkit/io/pcd_header.hpp"

using Catch::Contains;
using travkit::io::PcdHeader;

namespace {

PcdHeader parse(const std::string& text) {
  return travkit::io::parse_pcd_header(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// A valid header with some key lines replaced, or removed when the new line is empty.
std::string header_with(const std::map<std::string, std::string>& replaced) {
  const std::string keys[] = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                              "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  const std::string lines[] = {"VERSION 0.7", "FIELDS x y z", "SIZE 4 4 4", "TYPE F F F",
                               "COUNT 1 1 1", "WIDTH 2",      "HEIGHT 1",   "VIEWPOINT 0 0 0 1 0 0 0",
                               "POINTS 2",    "DATA ascii"};
  std::string text = "# .PCD v0.7 - Point Cloud Data file format\n";
  for (int i = 0; i < 10; ++i) {
    const auto it = replaced.find(keys[i]);
    const std::string& chosen = it == replaced.end() ? lines[i] : it->second;
    if (!chosen.empty()) text += chosen + "\n";
  }
  return text;
}

}  // namespace

TEST_CASE("PCD header: a complete v0.7 header", "[io][pcd]") {
  const PcdHeader h = parse(header_with({}));
  REQUIRE(h.version == "0.7");
  REQUIRE(h.fields.size() == 3);
  REQUIRE(h.fields[2].name == "z");
  REQUIRE(h.point_step == 12);
  REQUIRE(h.width == 2);
  REQUIRE(h.height == 1);
  REQUIRE(h.points == 2);
  REQUIRE(h.data_encoding == "ascii");
  REQUIRE(h.data_offset == header_with({}).size());
}

TEST_CASE("PCD header: optional keys, comments, blank lines and CRLF", "[io][pcd]") {
  SECTION("COUNT defaults to 1 and VIEWPOINT to identity") {
    const PcdHeader h = parse(header_with({{"COUNT", ""}, {"VIEWPOINT", ""}}));
    REQUIRE(h.fields[0].count == 1);
    REQUIRE(h.viewpoint[3] == 1.0f);
  }
  SECTION("v0.6 without WIDTH and HEIGHT: POINTS alone, unorganized") {
    const std::string text = "VERSION .6\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 5\nDATA ascii\n";
    const PcdHeader h = parse(text);
    REQUIRE(h.width == 5);
    REQUIRE(h.height == 1);
  }
  SECTION("comments, blank lines, CRLF") {
    const PcdHeader h = parse(
        "# c\r\n\r\nFIELDS x y z\r\n# SIZE 8\r\nSIZE 4 4 4\r\nTYPE F F F\r\nWIDTH 1\r\n"
        "HEIGHT 1\r\nPOINTS 1\r\nDATA binary\r\nXYZ");
    REQUIRE(h.data_encoding == "binary");
    REQUIRE(h.point_step == 12);
  }
  SECTION("padding fields may repeat") {
    const PcdHeader h = parse(header_with({{"FIELDS", "FIELDS x _ _"}}));
    REQUIRE(h.fields[1].name == "_");
  }
}

TEST_CASE("PCD header: missing keys are named", "[io][pcd]") {
  REQUIRE_THROWS_WITH(parse(header_with({{"FIELDS", ""}})), Contains("missing required key(s): FIELDS"));
  REQUIRE_THROWS_WITH(parse(header_with({{"SIZE", ""}})), Contains("missing required key(s): SIZE"));
  REQUIRE_THROWS_WITH(parse(header_with({{"TYPE", ""}})), Contains("missing required key(s): TYPE"));
  REQUIRE_THROWS_WITH(parse(header_with({{"WIDTH", ""}})), Contains("missing required key(s): WIDTH"));
  REQUIRE_THROWS_WITH(parse(header_with({{"POINTS", ""}})), Contains("missing required key(s): POINTS"));
  REQUIRE_THROWS_WITH(parse(header_with({{"DATA", ""}})), Contains("no DATA line"));
  REQUIRE_THROWS_WITH(parse(""), Contains("no DATA line"));
}

TEST_CASE("PCD header: malformed key lines", "[io][pcd]") {
  REQUIRE_THROWS_WITH(parse(header_with({{"HEIGHT", "HEIGHT 1\ncolour red"}})),
                      Contains("unknown key 'colour'"));
  REQUIRE_THROWS_WITH(parse(header_with({{"HEIGHT", "HEIGHT 1\nWIDTH 2"}})), Contains("WIDTH appears twice"));
  REQUIRE_THROWS_WITH(parse(header_with({{"WIDTH", "WIDTH 2 3"}})),
                      Contains("WIDTH takes 1 value(s), got 2"));
  REQUIRE_THROWS_WITH(parse(header_with({{"FIELDS", "FIELDS"}})), Contains("FIELDS has no values"));
  REQUIRE_THROWS_WITH(parse(header_with({{"WIDTH", "WIDTH two"}})), Contains("WIDTH value 'two' is not"));
  REQUIRE_THROWS_WITH(parse(header_with({{"WIDTH", "WIDTH -2"}})), Contains("WIDTH value '-2' is not"));
  REQUIRE_THROWS_WITH(parse(header_with({{"POINTS", "POINTS 2.5"}})), Contains("POINTS value '2.5'"));
  REQUIRE_THROWS_WITH(parse(header_with({{"VERSION", "VERSION 0.5"}})),
                      Contains("VERSION '0.5' is not supported"));
  REQUIRE_THROWS_WITH(parse(header_with({{"DATA", "DATA zip"}})), Contains("unknown DATA 'zip'"));
  REQUIRE_THROWS_WITH(parse(header_with({{"VIEWPOINT", "VIEWPOINT 0 0 0 1 0 0"}})),
                      Contains("VIEWPOINT takes 7 value(s), got 6"));
  REQUIRE_THROWS_WITH(parse(header_with({{"VIEWPOINT", "VIEWPOINT 0 0 0 0 0 0 0"}})),
                      Contains("quaternion non-zero"));
  REQUIRE_THROWS_WITH(parse(header_with({{"VIEWPOINT", "VIEWPOINT nan 0 0 1 0 0 0"}})),
                      Contains("VIEWPOINT must be 7 finite numbers"));
}

TEST_CASE("PCD header: FIELDS, SIZE, TYPE and COUNT must agree", "[io][pcd]") {
  REQUIRE_THROWS_WITH(parse(header_with({{"SIZE", "SIZE 4 4"}})),
                      Contains("FIELDS has 3 names but SIZE has 2 values"));
  REQUIRE_THROWS_WITH(parse(header_with({{"TYPE", "TYPE F F F F"}})),
                      Contains("FIELDS has 3 names but TYPE has 4 values"));
  REQUIRE_THROWS_WITH(parse(header_with({{"COUNT", "COUNT 1"}})),
                      Contains("FIELDS has 3 names but COUNT has 1 values"));
  REQUIRE_THROWS_WITH(parse(header_with({{"FIELDS", "FIELDS x y x"}})), Contains("field 'x' appears twice"));
}

TEST_CASE("PCD header: field types map onto PointCloud2 datatypes", "[io][pcd]") {
  using travkit::io::pcd_datatype;
  STATIC_REQUIRE(pcd_datatype('I', 1) == 1);
  STATIC_REQUIRE(pcd_datatype('U', 1) == 2);
  STATIC_REQUIRE(pcd_datatype('I', 2) == 3);
  STATIC_REQUIRE(pcd_datatype('U', 2) == 4);
  STATIC_REQUIRE(pcd_datatype('I', 4) == 5);
  STATIC_REQUIRE(pcd_datatype('U', 4) == 6);
  STATIC_REQUIRE(pcd_datatype('F', 4) == 7);
  STATIC_REQUIRE(pcd_datatype('F', 8) == 8);
  STATIC_REQUIRE(pcd_datatype('U', 8) == 0);
  REQUIRE_THROWS_WITH(parse(header_with({{"SIZE", "SIZE 4 4 2"}})),
                      Contains("field 'z' is TYPE F SIZE 2, which has no PointCloud2 datatype"));
  REQUIRE(parse(header_with({{"TYPE", "TYPE F F U"}})).fields[2].type == 'U');
  REQUIRE_THROWS_WITH(parse(header_with({{"SIZE", "SIZE 4 4 8"}, {"TYPE", "TYPE F F I"}})),
                      Contains("TYPE I SIZE 8"));
  REQUIRE_THROWS_WITH(parse(header_with({{"TYPE", "TYPE F F X"}})), Contains("TYPE X SIZE 4"));
  REQUIRE_THROWS_WITH(parse(header_with({{"TYPE", "TYPE F F FF"}})),
                      Contains("TYPE 'FF', expected F, U or I"));
  REQUIRE_THROWS_WITH(parse(header_with({{"SIZE", "SIZE 4 4 four"}})),
                      Contains("SIZE 'four', not an integer"));
  REQUIRE_THROWS_WITH(parse(header_with({{"COUNT", "COUNT 1 0 1"}})), Contains("field 'y' has COUNT '0'"));
}

TEST_CASE("PCD header: sizes must be consistent and bounded", "[io][pcd]") {
  REQUIRE_THROWS_WITH(parse(header_with({{"POINTS", "POINTS 3"}})),
                      Contains("WIDTH * HEIGHT = 2 * 1 = 2 but POINTS = 3"));
  SECTION("products that overflow 64 bits are caught, not wrapped") {
    const std::string text = header_with({{"WIDTH", "WIDTH 4294967295"},
                                          {"HEIGHT", "HEIGHT 4294967295"},
                                          {"POINTS", "POINTS 18446744065119617025"}});
    REQUIRE_THROWS_WITH(parse(text), Contains("exceeds the limit of 1073741824 bytes"));
  }
  REQUIRE_THROWS_WITH(parse(header_with({{"COUNT", "COUNT 1 1 4294967295"}})),
                      Contains("a point of more than 1073741824 bytes"));
  SECTION("an empty cloud still has a bounded row_step") {
    const std::string text =
        header_with({{"WIDTH", "WIDTH 100000000"}, {"HEIGHT", "HEIGHT 0"}, {"POINTS", "POINTS 0"}});
    REQUIRE_THROWS_WITH(parse(text), Contains("exceeds the limit"));
  }
}
