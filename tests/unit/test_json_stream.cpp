// JsonStream against nlohmann's own dump(2) of the same document built whole: the library's
// serializer is the independent method, the streamed bytes must be its bytes.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "inertc/report/json_stream.hpp"
#include "inertc/report/json_writer.hpp"

using inertc::Json;
using inertc::JsonSink;
using inertc::JsonStream;
using inertc::JsonTree;

namespace {

std::string streamed(const Json& document) {
  std::ostringstream out;
  inertc::write_json(out, document);
  return out.str();
}

std::string dumped(const Json& document) {
  return document.dump(2) + '\n';
}

// Rows enough that an array of them is written piece by piece (more than the 64 values a
// piece may hold), and each row small enough to be one piece.
Json many_rows(int n) {
  Json rows = Json::array();
  for (int i = 0; i < n; ++i)
    rows.push_back({{"number", i},
                    {"v", i * 0.1 - 3.0},
                    {"name", "ROW \"" + std::to_string(i) + "\"\n"},
                    {"empty", Json::array()},
                    {"nested", {{"none", nullptr}, {"list", {1, 2.5, "x"}}}}});
  return rows;
}

// The same document, put into `sink` as results_json puts its members: containers opened and
// closed, rows put whole.
void put_example(JsonSink& sink) {
  sink.open_object();
  sink.put("program", "inertc");
  sink.open_array("adjustments");
  sink.open_object();
  sink.put("vtpv", 12.345678901234567);
  sink.open_array("stations");
  for (int i = 0; i < 3; ++i) sink.put({{"ssn", 1000 + i}, {"held", i == 0}});
  sink.close();
  sink.open_array("residuals");
  sink.close();
  sink.open_object("nothing");
  sink.close();
  sink.put("rows", many_rows(40));
  sink.close();
  sink.close();
  sink.key("warnings");
  sink.open_array();
  sink.put("one \\ two");
  sink.close();
  sink.close();
}

Json example_whole() {
  Json adjustment = {{"vtpv", 12.345678901234567},
                     {"stations",
                      {{{"ssn", 1000}, {"held", true}},
                       {{"ssn", 1001}, {"held", false}},
                       {{"ssn", 1002}, {"held", false}}}},
                     {"residuals", Json::array()},
                     {"nothing", Json::object()},
                     {"rows", many_rows(40)}};
  Json document;
  document["program"] = "inertc";
  document["adjustments"] = Json::array({adjustment});
  document["warnings"] = Json::array({"one \\ two"});
  return document;
}

}  // namespace

TEST_CASE("JsonStream writes dump(2) of scalars, empty containers and small documents", "[json]") {
  for (const Json& document :
       {Json(nullptr), Json(true), Json(-7), Json(std::uint64_t{18446744073709551615U}), Json(0.1),
        Json(-0.0), Json(1e-300), Json(1e21), Json(123456789.125),
        Json(std::numeric_limits<double>::quiet_NaN()), Json("tab\there"), Json::object(),
        Json::array(), Json::array({Json::object(), Json::array(), nullptr}),
        Json{{"a", 1}, {"b", {{"c", Json::array()}}}}}) {
    INFO(document.dump());
    CHECK(streamed(document) == dumped(document));
  }
}

TEST_CASE("JsonStream writes dump(2) of strings and keys that need escapes", "[json]") {
  Json document;
  document["quote \" and backslash \\"] = "line\nbreak, carriage\rreturn, \x01 and \x1f";
  document["caf\xC3\xA9"] = "UTF-8 as is: \xE2\x80\x94 \xF0\x9F\x98\x80";
  document["slash/"] = "/";
  document[""] = "";
  document["\x7f"] = Json::array({"\b\f"});
  CHECK(streamed(document) == dumped(document));
}

TEST_CASE("JsonStream writes dump(2) of large nested documents piece by piece", "[json]") {
  Json document;
  document["rows"] = many_rows(500);
  document["matrix"] = Json::array();
  for (int i = 0; i < 30; ++i) {
    Json row = Json::array();
    for (int j = 0; j < 30; ++j) row.push_back(std::sin(i * 30.0 + j) * 1e3);
    document["matrix"].push_back(row);
  }
  // Deeper than the widest indentation run the writer keeps.
  Json deep = "bottom";
  for (int level = 0; level < 40; ++level) deep = Json{{"level", level}, {"inside", deep}};
  document["deep"] = deep;
  document["wide"] = Json::object();
  for (int i = 0; i < 200; ++i)
    document["wide"]["key" + std::to_string(i)] = i % 3 == 0 ? Json() : Json(i);
  CHECK(streamed(document) == dumped(document));
  CHECK(streamed(Json::array({document, document})) == dumped(Json::array({document, document})));
}

TEST_CASE("A document put into a JsonStream is the one a JsonTree builds, and its dump", "[json]") {
  std::ostringstream out;
  JsonStream stream(out);
  put_example(stream);
  stream.finish();
  JsonTree tree;
  put_example(tree);
  const Json built = tree.take();
  CHECK(built == example_whole());
  CHECK(out.str() == dumped(example_whole()));
  CHECK(out.str() == dumped(built));
}

TEST_CASE("JsonSink refuses keys out of place, unbalanced closes and a second document", "[json]") {
  std::ostringstream out;
  {
    JsonStream s(out);
    CHECK_THROWS_AS(s.key("top"), std::logic_error);
    s.open_object();
    CHECK_THROWS_AS(s.put(1), std::logic_error);  // a member without its key
    s.key("a");
    CHECK_THROWS_AS(s.key("b"), std::logic_error);
    CHECK_THROWS_AS(s.close(), std::logic_error);  // a key without its value
    s.put(1);
    s.open_array("list");
    CHECK_THROWS_AS(s.put("key", 1), std::logic_error);
    CHECK_THROWS_AS(s.finish(), std::logic_error);
    s.close();
    s.close();
    CHECK_THROWS_AS(s.close(), std::logic_error);
    CHECK_THROWS_AS(s.put(2), std::logic_error);
    s.finish();
  }
  JsonTree tree;
  tree.open_object();
  tree.put("a", 1);
  CHECK_THROWS_AS(tree.put("a", 2), std::logic_error);
  CHECK_THROWS_AS(tree.take(), std::logic_error);
}
