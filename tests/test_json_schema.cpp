// Issue 10.13: the JSON of info, evaluate and search, for every solver, follows the one schema
// in reports/schema/holdfast-output.schema.json. The validator below covers the keywords that
// file uses (type, required, properties, additionalProperties, items, enum, const, minLength,
// minItems, maxItems, $ref to #/$defs, allOf, oneOf); anything else in the schema fails the test.

#include "test_support.h"

#include <registry.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

using holdfast::test::dataset;
using holdfast::test::run_cli;
using holdfast::test::temp_dir;
using nlohmann::json;

namespace {

class Validator {
 public:
  explicit Validator(json schema) : root_(std::move(schema)) {}

  // Empty when `value` follows the schema; else the first problem, with its path.
  std::string check(const json& value) const { return check(value, root_, "$"); }

 private:
  static bool has_type(const json& value, const std::string& type) {
    if (type == "integer") return value.is_number_integer();
    if (type == "number") return value.is_number();
    if (type == "string") return value.is_string();
    if (type == "boolean") return value.is_boolean();
    if (type == "array") return value.is_array();
    if (type == "object") return value.is_object();
    if (type == "null") return value.is_null();
    throw std::logic_error("schema type " + type);
  }

  std::string check(const json& value, const json& schema, const std::string& path) const {
    static const std::vector<std::string> known = {"$schema", "$id", "title", "description", "$defs", "type",
                                                   "required", "properties", "additionalProperties", "items",
                                                   "enum", "const", "minLength", "minItems", "maxItems", "$ref",
                                                   "allOf", "oneOf"};
    for (const auto& [key, unused] : schema.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end()) throw std::logic_error("schema keyword " + key);
    }
    if (schema.contains("$ref")) {
      const std::string ref = schema["$ref"];
      return check(value, root_.at("$defs").at(ref.substr(std::string("#/$defs/").size())), path);
    }
    if (schema.contains("type")) {
      const json types = schema["type"].is_array() ? schema["type"] : json::array({schema["type"]});
      bool any = false;
      for (const auto& type : types) any = any || has_type(value, type.get<std::string>());
      if (!any) return path + ": " + value.dump() + " is not of type " + schema["type"].dump();
    }
    if (schema.contains("enum")) {
      const auto& choices = schema["enum"];
      if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
        return path + ": " + value.dump() + " is not one of " + choices.dump();
      }
    }
    if (schema.contains("const") && value != schema["const"]) return path + ": " + value.dump() + " is not " + schema["const"].dump();
    if (schema.contains("minLength") && value.is_string() && value.get<std::string>().size() < schema["minLength"].get<std::size_t>()) {
      return path + ": the string is too short";
    }
    if (value.is_array()) {
      if (schema.contains("minItems") && value.size() < schema["minItems"].get<std::size_t>()) return path + ": too few items";
      if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<std::size_t>()) return path + ": too many items";
      if (schema.contains("items")) {
        for (std::size_t i = 0; i < value.size(); ++i) {
          if (auto problem = check(value[i], schema["items"], path + "[" + std::to_string(i) + "]"); !problem.empty()) {
            return problem;
          }
        }
      }
    }
    if (value.is_object()) {
      if (schema.contains("required")) {
        for (const auto& key : schema["required"]) {
          if (!value.contains(key.get<std::string>())) return path + ": no key " + key.get<std::string>();
        }
      }
      for (const auto& [key, item] : value.items()) {
        const json* sub = nullptr;
        if (schema.contains("properties") && schema["properties"].contains(key)) {
          sub = &schema["properties"][key];
        } else if (schema.contains("additionalProperties")) {
          sub = &schema["additionalProperties"];
        }
        if (sub != nullptr) {
          if (auto problem = check(item, *sub, path + "." + key); !problem.empty()) return problem;
        }
      }
    }
    if (schema.contains("allOf")) {
      for (const auto& part : schema["allOf"]) {
        if (auto problem = check(value, part, path); !problem.empty()) return problem;
      }
    }
    if (schema.contains("oneOf")) {
      int matches = 0;
      std::string problems;
      for (const auto& part : schema["oneOf"]) {
        const std::string problem = check(value, part, path);
        if (problem.empty()) {
          ++matches;
        } else {
          problems += " [" + part.value("title", "?") + ": " + problem + "]";
        }
      }
      if (matches != 1) return path + ": matches " + std::to_string(matches) + " of oneOf" + problems;
    }
    return {};
  }

  json root_;
};

const Validator& schema() {
  static const Validator validator = [] {
    std::ifstream in(dataset("../reports/schema/holdfast-output.schema.json"));
    return Validator(json::parse(in));
  }();
  return validator;
}

json output_of(const std::vector<std::string>& args) {
  const auto run = run_cli(args);
  EXPECT_EQ(run.status, 0) << run.err;
  return json::parse(run.out);
}

}  // namespace

TEST(JsonSchema, EveryCommandAndSolverFollowsIt) {
  std::vector<std::vector<std::string>> commands = {
      {"info", dataset("square.xy"), "--json"},
      {"info", dataset("pawn-312.off"), "--refine", "1", "--json"},
      {"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--mu", "0", "--json"},
      {"evaluate", dataset("octahedron.off"), "--elements", "0,2,5,7", "--mu", "0.4", "--json"},
      {"evaluate", dataset("cube.off"), "--contacts", dataset("cube-contacts.csv"), "--mu", "0", "--json"},
  };
  for (const auto& entry : holdfast::solver_registry()) {
    commands.push_back({"search", dataset("lshape.xy"), "--points", "4", "--solver", entry.id, "--json"});
    commands.push_back({"search", dataset("octahedron.off"), "--points", "4", "--mu", "0.3", "--solver", entry.id,
                        "--json"});
  }
  for (const auto& args : commands) {
    std::string what;
    for (const auto& arg : args) what += arg + " ";
    EXPECT_EQ(schema().check(output_of(args)), "") << what;
  }
}

TEST(JsonSchema, TheValidatorRejectsWhatBreaksIt) {
  const json good = output_of({"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--json"});
  ASSERT_EQ(schema().check(good), "");
  json number_as_text = good;
  number_as_text["q1"] = "0.5";
  EXPECT_NE(schema().check(number_as_text), "");
  json no_count = good;
  no_count.erase("element_count");
  EXPECT_NE(schema().check(no_count), "");
  json search = output_of({"search", dataset("square.xy"), "--points", "3", "--solver", "exhaustive", "--json"});
  ASSERT_EQ(schema().check(search), "");
  EXPECT_TRUE(search.at("start").is_null());  // a solver without starts: null, never ""
  search["start"] = "";
  EXPECT_NE(schema().check(search), "");
  search["start"] = nullptr;
  search["solver_settings"]["max_subsets"] = json::array({1});
  EXPECT_NE(schema().check(search), "");
}
