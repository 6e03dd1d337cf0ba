// pagmo2 behind the C interface of pagmo_module_abi.h: NSGA-II with a batch evaluator that
// hands each generation to slamperf explore at once, and the exact hypervolume.
#include "runner/explore/pagmo/pagmo_module_abi.h"

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/default_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/generic.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <numeric>
#include <vector>

namespace {

struct StopSearch {};

// pagmo wants the integer dimensions last; `order[k]` is the caller's dimension at pagmo's k.
struct Evaluator {
  slamperf_explore_eval_fn eval;
  void* context;
  size_t dim, nobj;
  std::vector<size_t> order;

  pagmo::vector_double evaluate(const pagmo::vector_double& dvs) const {
    const size_t count = dvs.size() / dim;
    std::vector<double> xs(dvs.size());
    for (size_t i = 0; i < count; ++i)
      for (size_t k = 0; k < dim; ++k) xs[i * dim + order[k]] = dvs[i * dim + k];
    pagmo::vector_double f(count * nobj);
    if (eval(context, xs.data(), count, dim, f.data(), nobj) != 0) throw StopSearch{};
    return f;
  }
};

struct Problem {
  const Evaluator* evaluator = nullptr;
  pagmo::vector_double lower, upper;
  pagmo::vector_double::size_type nix = 0;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return evaluator->evaluate(x); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
  pagmo::vector_double::size_type get_nobj() const { return evaluator->nobj; }
  pagmo::vector_double::size_type get_nix() const { return nix; }
};

struct BatchEvaluator {
  const Evaluator* evaluator = nullptr;
  pagmo::vector_double operator()(const pagmo::problem&, const pagmo::vector_double& dvs) const {
    return evaluator->evaluate(dvs);
  }
};

void set_error(char* error, size_t size, const char* text) {
  if (size) std::snprintf(error, size, "%s", text);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int slamperf_explore_nsga2(
    const slamperf_explore_nsga2_spec* spec, slamperf_explore_eval_fn eval, void* context, char* error,
    size_t error_size) {
  try {
    Evaluator evaluator{eval, context, spec->dim, spec->nobj, {}};
    for (size_t k = 0; k < spec->dim; ++k)
      if (!spec->integer[k]) evaluator.order.push_back(k);
    for (size_t k = 0; k < spec->dim; ++k)
      if (spec->integer[k]) evaluator.order.push_back(k);
    Problem udp;
    udp.evaluator = &evaluator;
    for (size_t k : evaluator.order) {
      udp.lower.push_back(spec->lower[k]);
      udp.upper.push_back(spec->upper[k]);
      if (spec->integer[k]) ++udp.nix;
    }
    pagmo::problem problem{udp};
    pagmo::population population{problem, 0u, static_cast<unsigned>(spec->seed)};
    pagmo::vector_double x0(spec->dim);
    for (size_t k = 0; k < spec->dim; ++k) x0[k] = spec->x0[evaluator.order[k]];
    population.push_back(x0, pagmo::vector_double(spec->f0, spec->f0 + spec->nobj));

    // The rest of the first generation, drawn with the seed and evaluated as one batch.
    pagmo::detail::random_engine_type engine(static_cast<pagmo::detail::random_engine_type::result_type>(spec->seed));
    pagmo::vector_double dvs;
    for (size_t i = 1; i < spec->population; ++i) {
      auto x = pagmo::random_decision_vector(problem, engine);
      dvs.insert(dvs.end(), x.begin(), x.end());
    }
    const auto f = evaluator.evaluate(dvs);
    for (size_t i = 0; i + 1 < spec->population; ++i)
      population.push_back(pagmo::vector_double(dvs.begin() + i * spec->dim, dvs.begin() + (i + 1) * spec->dim),
                           pagmo::vector_double(f.begin() + i * spec->nobj, f.begin() + (i + 1) * spec->nobj));

    pagmo::nsga2 algorithm{1u, 0.95, 10., 1. / static_cast<double>(spec->dim), 50., static_cast<unsigned>(spec->seed)};
    algorithm.set_bfe(pagmo::bfe{BatchEvaluator{&evaluator}});
    for (;;) population = algorithm.evolve(population);
  } catch (const StopSearch&) {
    return 0;
  } catch (const std::exception& e) {
    set_error(error, error_size, e.what());
  } catch (...) {
    set_error(error, error_size, "unknown error in pagmo");
  }
  return -1;
}

extern "C" __attribute__((visibility("default"))) int slamperf_explore_hypervolume(
    const double* points, size_t count, size_t nobj, const double* ref, double* volume, char* error,
    size_t error_size) {
  try {
    if (count == 0) {
      *volume = 0;
      return 0;
    }
    std::vector<pagmo::vector_double> set(count);
    for (size_t i = 0; i < count; ++i) set[i].assign(points + i * nobj, points + (i + 1) * nobj);
    pagmo::hypervolume hv(set, true);
    *volume = hv.compute(pagmo::vector_double(ref, ref + nobj));
    return 0;
  } catch (const std::exception& e) {
    set_error(error, error_size, e.what());
  }
  return -1;
}
