#include <algorithm>
#include <exception>

#include "runner/common/error.h"
#include "runner/explore/optimizer.h"
#include "runner/explore/pagmo_module.h"

namespace slamperf::explore {
namespace {

struct Context {
  const EvaluateBatch* evaluate;
  std::exception_ptr error;  // thrown by the evaluator: rethrown once the module returned
};

int evaluate_batch(void* context, const double* xs, size_t count, size_t dim, double* f_out, size_t nobj) {
  auto* c = static_cast<Context*>(context);
  std::vector<std::vector<double>> batch(count);
  for (size_t i = 0; i < count; ++i) batch[i].assign(xs + i * dim, xs + (i + 1) * dim);
  std::vector<Fitness> fs;
  bool more = false;
  try {
    more = (*c->evaluate)(batch, fs);
  } catch (...) {
    c->error = std::current_exception();
    return 1;
  }
  for (size_t i = 0; i < fs.size(); ++i) std::copy(fs[i].begin(), fs[i].begin() + static_cast<long>(nobj), f_out + i * nobj);
  return more && fs.size() == count ? 0 : 1;
}

}  // namespace

void run_nsga2(const OptimizerSetup& setup, const EvaluateBatch& evaluate) {
  const auto& module = pagmo_module();
  std::vector<double> lower, upper;
  std::vector<unsigned char> integer;
  for (const auto& d : setup.dimensions) {
    lower.push_back(d.lower);
    upper.push_back(d.upper);
    integer.push_back(d.integer ? 1 : 0);
  }
  slamperf_explore_nsga2_spec spec{};
  spec.dim = setup.dimensions.size();
  spec.lower = lower.data();
  spec.upper = upper.data();
  spec.integer = integer.data();
  spec.nobj = setup.f0.size();
  spec.population = kNsga2Population;
  spec.x0 = setup.x0.data();
  spec.f0 = setup.f0.data();
  spec.seed = setup.seed;
  Context context{&evaluate, nullptr};
  char error[512] = "";
  const int status = module.nsga2(&spec, evaluate_batch, &context, error, sizeof error);
  if (context.error) std::rethrow_exception(context.error);
  if (status != 0)
    throw UserError(std::string("explore: NSGA-II failed: ") + error);
}

}  // namespace slamperf::explore
