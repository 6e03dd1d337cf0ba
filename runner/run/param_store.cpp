#include "runner/run/param_store.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "runner/common/error.h"

namespace slamperf::run {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    size_t pos = text.find(sep, start);
    parts.push_back(text.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return parts;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

bool is_vector(slamperf_param_type t) {
  return t == SLAMPERF_PARAM_INT_VECTOR || t == SLAMPERF_PARAM_DOUBLE_VECTOR ||
         t == SLAMPERF_PARAM_STRING_VECTOR;
}

std::string fmt_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

int64_t parse_int(const std::string& text) {
  std::string t = trim(text);
  int64_t v = 0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range && ptr == t.data() + t.size())
    throw std::invalid_argument("'" + text + "' is out of range for a 64-bit integer");
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
    throw std::invalid_argument("'" + text + "' is not an integer");
  return v;
}

double parse_double(const std::string& text) {
  std::string t = trim(text);
  char* end = nullptr;
  double v = t.empty() ? 0 : std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
    throw std::invalid_argument("'" + text + "' is not a finite number");
  return v;
}

void check_range(const ParamDecl& decl, double v, const std::string& text) {
  if (decl.has_range && (v < decl.min || v > decl.max))
    throw std::invalid_argument(trim(text) + " is outside the range [" + fmt_number(decl.min) +
                                ", " + fmt_number(decl.max) + "]");
}

void check_choice(const ParamDecl& decl, const std::string& element, bool numeric) {
  if (decl.choices.empty()) return;
  for (const auto& c : decl.choices) {
    if (numeric) {
      if (parse_double(c) == parse_double(element)) return;
    } else if (c == element) {
      return;
    }
  }
  std::string list;
  for (const auto& c : decl.choices) list += (list.empty() ? "" : "|") + c;
  throw std::invalid_argument("'" + trim(element) + "' is not one of " + list);
}

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

}  // namespace

const char* to_string(slamperf_param_type type) {
  switch (type) {
    case SLAMPERF_PARAM_BOOL: return "bool";
    case SLAMPERF_PARAM_INT: return "int";
    case SLAMPERF_PARAM_FLOAT: return "float";
    case SLAMPERF_PARAM_DOUBLE: return "double";
    case SLAMPERF_PARAM_STRING: return "string";
    case SLAMPERF_PARAM_INT_VECTOR: return "int-vector";
    case SLAMPERF_PARAM_DOUBLE_VECTOR: return "double-vector";
    case SLAMPERF_PARAM_STRING_VECTOR: return "string-vector";
  }
  return "unknown";
}

ParamValue parse_param_value(const ParamDecl& decl, const std::string& text) {
  ParamValue v;
  switch (decl.type) {
    case SLAMPERF_PARAM_BOOL: {
      std::string t = trim(text);
      if (t == "true" || t == "1") v.b = true;
      else if (t == "false" || t == "0") v.b = false;
      else throw std::invalid_argument("'" + text + "' is not a boolean (true, false, 1, 0)");
      return v;
    }
    case SLAMPERF_PARAM_INT:
      v.i = parse_int(text);
      check_range(decl, static_cast<double>(v.i), text);
      check_choice(decl, text, true);
      return v;
    case SLAMPERF_PARAM_FLOAT:
    case SLAMPERF_PARAM_DOUBLE:
      v.d = parse_double(text);
      check_range(decl, v.d, text);
      check_choice(decl, text, true);
      return v;
    case SLAMPERF_PARAM_STRING:
      check_choice(decl, text, false);
      v.s = text;
      return v;
    case SLAMPERF_PARAM_INT_VECTOR:
    case SLAMPERF_PARAM_DOUBLE_VECTOR:
    case SLAMPERF_PARAM_STRING_VECTOR: {
      std::vector<std::string> elements;
      if (!trim(text).empty()) elements = split(text, ',');
      size_t n = elements.size();
      // One value broadcasts to a fixed-length numeric vector (SLAMBench's float3 "8" = 8,8,8).
      bool broadcast = decl.type != SLAMPERF_PARAM_STRING_VECTOR && decl.vector_length > 1 && n == 1;
      if (decl.vector_length != 0 && n != decl.vector_length && !broadcast)
        throw std::invalid_argument("'" + text + "' has " + std::to_string(n) + " element(s), " +
                                    std::to_string(decl.vector_length) + " expected");
      for (const auto& e : elements) {
        if (decl.type == SLAMPERF_PARAM_INT_VECTOR) {
          v.iv.push_back(parse_int(e));
          check_range(decl, static_cast<double>(v.iv.back()), e);
          check_choice(decl, e, true);
        } else if (decl.type == SLAMPERF_PARAM_DOUBLE_VECTOR) {
          v.dv.push_back(parse_double(e));
          check_range(decl, v.dv.back(), e);
          check_choice(decl, e, true);
        } else {
          check_choice(decl, e, false);
          v.sv.push_back(e);
        }
      }
      if (broadcast) {
        v.iv.resize(v.iv.empty() ? 0 : decl.vector_length, v.iv.empty() ? 0 : v.iv[0]);
        v.dv.resize(v.dv.empty() ? 0 : decl.vector_length, v.dv.empty() ? 0 : v.dv[0]);
      }
      return v;
    }
  }
  throw std::invalid_argument("unknown parameter type");
}

bool ParamStore::declare(const slamperf_param_decl& raw, std::string& error) {
  std::string name = raw.name ? raw.name : "";
  if (!valid_name(name)) {
    error = "parameter name '" + name + "' is not [a-z0-9-]+";
    return false;
  }
  if (find(name)) {
    error = "parameter '" + name + "' declared twice";
    return false;
  }
  if (raw.type > SLAMPERF_PARAM_STRING_VECTOR) {
    error = "parameter '" + name + "' has unknown type " + std::to_string(raw.type);
    return false;
  }
  Param p;
  p.decl.type = static_cast<slamperf_param_type>(raw.type);
  p.decl.name = name;
  p.decl.description = raw.description ? raw.description : "";
  p.decl.default_value = raw.default_value ? raw.default_value : "";
  if (raw.choices && *raw.choices) p.decl.choices = split(raw.choices, '|');
  p.decl.has_range = raw.has_range != 0;
  p.decl.min = raw.min;
  p.decl.max = raw.max;
  p.decl.vector_length = is_vector(p.decl.type) ? raw.vector_length : 0;
  if (p.decl.has_range && !(p.decl.min <= p.decl.max)) {
    error = "parameter '" + name + "' has an empty range";
    return false;
  }
  try {
    p.value = parse_param_value(p.decl, p.decl.default_value);
  } catch (const std::invalid_argument& e) {
    error = "parameter '" + name + "': default " + e.what();
    return false;
  }
  p.text = p.decl.default_value;
  params_.push_back(std::move(p));
  return true;
}

void ParamStore::set(const std::string& name, const std::string& text, const std::string& context) {
  for (auto& p : params_) {
    if (p.decl.name != name) continue;
    if (p.user_given) throw UsageError(context + ": parameter given twice");
    try {
      p.value = parse_param_value(p.decl, text);
    } catch (const std::invalid_argument& e) {
      throw UsageError(context + ": " + e.what() + " (" + to_string(p.decl.type) + " parameter)");
    }
    p.text = text;
    p.user_given = true;
    return;
  }
  std::string known;
  for (const auto& p : params_) known += (known.empty() ? "" : ", ") + p.decl.name;
  throw UsageError(context + ": unknown parameter '" + name + "' (declared: " +
                   (known.empty() ? "none" : known) + ")");
}

const Param* ParamStore::find(const std::string& name) const {
  for (const auto& p : params_)
    if (p.decl.name == name) return &p;
  return nullptr;
}

nlohmann::json ParamStore::values_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : params_) {
    const auto& v = p.value;
    switch (p.decl.type) {
      case SLAMPERF_PARAM_BOOL: j[p.decl.name] = v.b; break;
      case SLAMPERF_PARAM_INT: j[p.decl.name] = v.i; break;
      case SLAMPERF_PARAM_FLOAT:
      case SLAMPERF_PARAM_DOUBLE: j[p.decl.name] = v.d; break;
      case SLAMPERF_PARAM_STRING: j[p.decl.name] = v.s; break;
      case SLAMPERF_PARAM_INT_VECTOR: j[p.decl.name] = v.iv; break;
      case SLAMPERF_PARAM_DOUBLE_VECTOR: j[p.decl.name] = v.dv; break;
      case SLAMPERF_PARAM_STRING_VECTOR: j[p.decl.name] = v.sv; break;
    }
  }
  return j;
}

nlohmann::json ParamStore::declarations_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : params_) {
    nlohmann::json d = {{"name", p.decl.name},
                        {"type", to_string(p.decl.type)},
                        {"default", p.decl.default_value},
                        {"description", p.decl.description}};
    if (!p.decl.choices.empty()) d["choices"] = p.decl.choices;
    if (p.decl.has_range) {
      d["min"] = p.decl.min;
      d["max"] = p.decl.max;
    }
    if (p.decl.vector_length) d["vector_length"] = p.decl.vector_length;
    list.push_back(d);
  }
  return list;
}

}  // namespace slamperf::run
