// The parameters `slamperf explore` searches, as a box of decision variables: every declared
// parameter with a range or a choice list by default, or those named by --space (which also
// narrows a range or a choice list). Each dimension maps a double to a parameter value:
// floats as they are, log-scaled ones by their logarithm, integers rounded, choices by their
// index; a vector parameter of fixed length gives one dimension per element.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "runner/run/param_store.h"

namespace slamperf::explore {

enum class Scale { Linear, Log };

struct Dimension {
  double lower = 0, upper = 0;  // in decision space (log of the value when Scale::Log)
  bool integer = false;         // integer steps in decision space (ints, choice indices)
};

struct SpaceParam {
  std::string name;
  run::ParamDecl decl;
  std::vector<std::string> choices;  // non-empty: a choice among these values
  double lower = 0, upper = 0;       // range of each element otherwise
  bool integer = false;              // values are whole numbers
  Scale scale = Scale::Linear;
  uint32_t elements = 1;             // > 1 for a vector parameter
  std::string spec;                  // as the user wrote it ("" when taken from the declaration)
};

// Parameter name -> value in command-line syntax ("0.25", "fast", "10,5,4").
using ParamValues = std::map<std::string, std::string>;

class SearchSpace {
 public:
  // `specs`: the --space arguments; empty means every declared parameter with a range or a
  // choice list except those in `fixed` (given with -p). Throws UsageError naming the option.
  static SearchSpace build(const run::ParamStore& declared, const std::vector<std::string>& specs,
                           const std::vector<std::string>& fixed);

  const std::vector<SpaceParam>& params() const { return params_; }
  const std::vector<Dimension>& dimensions() const { return dimensions_; }

  // Decision vector -> parameter values (clamped to the box, integers rounded).
  ParamValues decode(const std::vector<double>& x) const;
  // Parameter values -> the nearest decision vector inside the box (for the defaults).
  std::vector<double> encode(const ParamValues& values) const;

 private:
  std::vector<SpaceParam> params_;
  std::vector<Dimension> dimensions_;
};

// "%.9g": what a float parameter is written as, everywhere.
std::string format_value(double v);

}  // namespace slamperf::explore
