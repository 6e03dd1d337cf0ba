// Typed parameter store of one plugin instance: declarations from the plugin (configure),
// values from the command line (-p alias.name=value), validated against the declaration
// (type, range, choice list, vector length with one-value broadcast) before anything runs.
#pragma once

#include <slamperf/plugin.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace slamperf::run {

struct ParamDecl {
  slamperf_param_type type = SLAMPERF_PARAM_BOOL;
  std::string name;
  std::string description;
  std::string default_value;
  std::vector<std::string> choices;  // empty: any value
  bool has_range = false;
  double min = 0, max = 0;
  uint32_t vector_length = 0;  // vectors: required element count, 0 = any
};

// A parsed value; only the members of the declaration's type are meaningful.
struct ParamValue {
  bool b = false;
  int64_t i = 0;
  double d = 0;
  std::string s;
  std::vector<int64_t> iv;
  std::vector<double> dv;
  std::vector<std::string> sv;
};

struct Param {
  ParamDecl decl;
  ParamValue value;
  std::string text;        // the value in command-line syntax
  bool user_given = false;
};

const char* to_string(slamperf_param_type type);  // "bool", "int", "float", ...

// Parses `text` against `decl`; throws std::invalid_argument with the reason (no context).
ParamValue parse_param_value(const ParamDecl& decl, const std::string& text);

class ParamStore {
 public:
  // Copies and checks a plugin's declaration (name syntax, unique, type, default valid).
  // Returns false and sets `error` on a bad declaration.
  bool declare(const slamperf_param_decl& raw, std::string& error);
  // Sets a user value; throws UsageError naming `context` (e.g. "-p fast.iterations=x").
  void set(const std::string& name, const std::string& text, const std::string& context);

  const Param* find(const std::string& name) const;
  const std::vector<Param>& params() const { return params_; }
  // {name: typed value} of every parameter.
  nlohmann::json values_json() const;
  // [{name, type, default, description, choices, min, max, vector_length}]
  nlohmann::json declarations_json() const;

 private:
  std::vector<Param> params_;
};

}  // namespace slamperf::run
