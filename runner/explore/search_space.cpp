#include "runner/explore/search_space.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "runner/common/error.h"

namespace slamperf::explore {
namespace {

bool is_numeric(slamperf_param_type t) {
  return t == SLAMPERF_PARAM_INT || t == SLAMPERF_PARAM_FLOAT || t == SLAMPERF_PARAM_DOUBLE ||
         t == SLAMPERF_PARAM_INT_VECTOR || t == SLAMPERF_PARAM_DOUBLE_VECTOR;
}
bool is_vector(slamperf_param_type t) {
  return t == SLAMPERF_PARAM_INT_VECTOR || t == SLAMPERF_PARAM_DOUBLE_VECTOR ||
         t == SLAMPERF_PARAM_STRING_VECTOR;
}
bool is_integer_type(slamperf_param_type t) { return t == SLAMPERF_PARAM_INT || t == SLAMPERF_PARAM_INT_VECTOR; }

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t begin = 0;
  for (;;) {
    size_t end = text.find(sep, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string range_text(const run::ParamDecl& d) { return "[" + format_value(d.min) + ", " + format_value(d.max) + "]"; }

SpaceParam from_spec(const run::ParamDecl& decl, const std::string& spec, const std::string& value) {
  const std::string where = "--space " + spec + ": ";
  SpaceParam p;
  p.name = decl.name;
  p.decl = decl;
  p.spec = spec;
  p.elements = is_vector(decl.type) ? std::max<uint32_t>(decl.vector_length, 1) : 1;
  if (value.find('|') != std::string::npos) {
    std::set<std::string> seen;
    for (const auto& choice : split(value, '|')) {
      try {
        run::parse_param_value(decl, choice);
      } catch (const std::invalid_argument& e) {
        throw UsageError(where + "'" + choice + "' is not a valid value of " + decl.name + ": " + e.what());
      }
      if (!seen.insert(choice).second) throw UsageError(where + "'" + choice + "' is listed twice");
      p.choices.push_back(choice);
    }
    p.elements = 1;  // a vector choice is one whole value
    return p;
  }
  auto parts = split(value, ':');
  if (parts.size() < 2 || parts.size() > 3)
    throw UsageError(where + "expected NAME=LO:HI[:int|:log] or NAME=a|b|c");
  if (!is_numeric(decl.type))
    throw UsageError(where + decl.name + " is a " + run::to_string(decl.type) + " parameter: give a choice list (a|b)");
  if (!decl.choices.empty())
    throw UsageError(where + decl.name + " takes one of its declared values: give a choice list of them");
  if (is_vector(decl.type) && decl.vector_length == 0)
    throw UsageError(where + decl.name + " is a vector of any length: give a choice list of whole values");
  if (!parse_number(parts[0], p.lower) || !parse_number(parts[1], p.upper))
    throw UsageError(where + "'" + parts[0] + ":" + parts[1] + "' is not a range of two numbers");
  if (!(p.lower < p.upper)) throw UsageError(where + "empty or inverted range (LO must be below HI)");
  p.integer = is_integer_type(decl.type);
  if (parts.size() == 3) {
    if (parts[2] == "int") p.integer = true;
    else if (parts[2] == "log") p.scale = Scale::Log;
    else throw UsageError(where + "unknown modifier ':" + parts[2] + "' (valid: int, log)");
  }
  if (is_integer_type(decl.type) && (p.lower != std::floor(p.lower) || p.upper != std::floor(p.upper)))
    throw UsageError(where + decl.name + " is an integer parameter: the range needs whole numbers");
  if (p.scale == Scale::Log && p.lower <= 0) throw UsageError(where + "a log-scaled range needs LO > 0");
  if (p.integer && std::ceil(p.lower) >= std::floor(p.upper))
    throw UsageError(where + "the range holds fewer than two whole numbers");
  if (decl.has_range && (p.lower < decl.min || p.upper > decl.max))
    throw UsageError(where + "outside " + decl.name + "'s declared range " + range_text(decl));
  return p;
}

// The space a declared parameter gives by itself; false when it has no range or choice list.
bool from_declaration(const run::ParamDecl& decl, SpaceParam& p) {
  p = SpaceParam{};
  p.name = decl.name;
  p.decl = decl;
  if (!decl.choices.empty()) {
    if (is_vector(decl.type) || decl.choices.size() < 2) return false;
    p.choices = decl.choices;
    return true;
  }
  if (!decl.has_range || !is_numeric(decl.type) || !(decl.min < decl.max)) return false;
  if (is_vector(decl.type)) {
    if (decl.vector_length == 0) return false;
    p.elements = decl.vector_length;
  }
  p.lower = decl.min;
  p.upper = decl.max;
  p.integer = is_integer_type(decl.type);
  return !p.integer || std::ceil(p.lower) < std::floor(p.upper);
}

Dimension dimension_of(const SpaceParam& p) {
  if (!p.choices.empty()) return {0, static_cast<double>(p.choices.size() - 1), true};
  if (p.scale == Scale::Log) return {std::log(p.lower), std::log(p.upper), false};
  if (p.integer) return {std::ceil(p.lower), std::floor(p.upper), true};
  return {p.lower, p.upper, false};
}

double element_value(const SpaceParam& p, const Dimension& d, double x) {
  x = std::clamp(x, d.lower, d.upper);
  double v = p.scale == Scale::Log ? std::exp(x) : x;
  if (p.integer) v = std::clamp(std::round(v), std::ceil(p.lower), std::floor(p.upper));
  return v;
}

}  // namespace

std::string format_value(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

SearchSpace SearchSpace::build(const run::ParamStore& declared, const std::vector<std::string>& specs,
                               const std::vector<std::string>& fixed) {
  SearchSpace space;
  std::set<std::string> named;
  for (const auto& spec : specs) {
    const size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw UsageError("--space " + spec + ": expected NAME=LO:HI[:int|:log] or NAME=a|b|c");
    const std::string name = spec.substr(0, eq);
    const run::Param* param = declared.find(name);
    if (!param) throw UsageError("--space " + spec + ": unknown parameter '" + name + "' (see slamperf params)");
    if (std::find(fixed.begin(), fixed.end(), name) != fixed.end())
      throw UsageError("--space " + spec + ": " + name + " is fixed with -p; explore it or fix it, not both");
    if (!named.insert(name).second) throw UsageError("--space " + spec + ": " + name + " is given twice");
    space.params_.push_back(from_spec(param->decl, spec, spec.substr(eq + 1)));
  }
  if (specs.empty()) {
    for (const auto& param : declared.params()) {
      if (std::find(fixed.begin(), fixed.end(), param.decl.name) != fixed.end()) continue;
      SpaceParam p;
      if (from_declaration(param.decl, p)) space.params_.push_back(p);
    }
    if (space.params_.empty())
      throw UsageError("the plugin declares no parameter with a range or a choice list: name some with --space");
  }
  for (const auto& p : space.params_)
    for (uint32_t e = 0; e < p.elements; ++e) space.dimensions_.push_back(dimension_of(p));
  return space;
}

ParamValues SearchSpace::decode(const std::vector<double>& x) const {
  ParamValues values;
  size_t k = 0;
  for (const auto& p : params_) {
    if (!p.choices.empty()) {
      const auto& d = dimensions_[k++];
      values[p.name] = p.choices[static_cast<size_t>(std::clamp(std::round(x[k - 1]), d.lower, d.upper))];
      continue;
    }
    std::string text;
    for (uint32_t e = 0; e < p.elements; ++e, ++k)
      text += (e ? "," : "") + format_value(element_value(p, dimensions_[k], x[k]));
    values[p.name] = text;
  }
  return values;
}

std::vector<double> SearchSpace::encode(const ParamValues& values) const {
  std::vector<double> x;
  for (const auto& p : params_) {
    const auto it = values.find(p.name);
    const std::string text = it == values.end() ? p.decl.default_value : it->second;
    if (!p.choices.empty()) {
      size_t index = 0;
      for (size_t i = 0; i < p.choices.size(); ++i) {
        double a = 0, b = 0;
        if (p.choices[i] == text || (parse_number(p.choices[i], a) && parse_number(text, b) && a == b)) index = i;
      }
      x.push_back(static_cast<double>(index));
      continue;
    }
    auto elements = split(text, ',');
    for (uint32_t e = 0; e < p.elements; ++e) {
      const auto& d = dimensions_[x.size()];
      double v = 0;
      if (!parse_number(elements[std::min<size_t>(e, elements.size() - 1)], v)) v = p.lower;
      v = std::clamp(v, p.lower, p.upper);
      x.push_back(std::clamp(p.scale == Scale::Log ? std::log(v) : v, d.lower, d.upper));
      if (d.integer) x.back() = std::round(x.back());
    }
  }
  return x;
}

}  // namespace slamperf::explore
