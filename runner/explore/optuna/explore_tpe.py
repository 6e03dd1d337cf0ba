"""Optuna's multi-objective TPE for `slamperf explore --optimizer tpe`, driven over pipes: one
JSON object per line in, one per line out. Decision variables come as a box (integer or real
dimensions, log scales already applied by explore); every objective is minimised.

  {"cmd": "init", "dims": [[lo, hi, is_int], ...], "nobj": M, "seed": S, "x0": [...], "f0": [...]}
  {"cmd": "ask"}                             -> {"number": N, "x": [...]}
  {"cmd": "tell", "number": N, "values": [...] | null}   (null: infeasible)  -> {"ok": true}
"""

import json
import logging
import sys
import warnings

warnings.filterwarnings("ignore")
import optuna  # noqa: E402

optuna.logging.set_verbosity(logging.WARNING)


def main() -> int:
    study, dims, pending = None, [], {}
    for line in sys.stdin:
        msg = json.loads(line)
        if msg["cmd"] == "init":
            dims = msg["dims"]
            sampler = optuna.samplers.TPESampler(seed=msg["seed"], n_startup_trials=10, multivariate=True)
            study = optuna.create_study(directions=["minimize"] * msg["nobj"], sampler=sampler)
            dist = distributions(dims)
            study.add_trial(optuna.trial.create_trial(
                params={f"d{k}": (int(round(v)) if d[2] else float(v)) for k, (v, d) in enumerate(zip(msg["x0"], dims))},
                distributions=dist, values=msg["f0"]))
            reply = {"ok": True}
        elif msg["cmd"] == "ask":
            trial = study.ask(distributions(dims))
            pending[trial.number] = trial
            reply = {"number": trial.number, "x": [float(trial.params[f"d{k}"]) for k in range(len(dims))]}
        elif msg["cmd"] == "tell":
            trial = pending.pop(msg["number"])
            if msg["values"] is None:
                study.tell(trial, state=optuna.trial.TrialState.FAIL)
            else:
                study.tell(trial, msg["values"])
            reply = {"ok": True}
        else:
            reply = {"error": f"unknown command {msg['cmd']!r}"}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()
    return 0


def distributions(dims):
    return {f"d{k}": (optuna.distributions.IntDistribution(int(lo), int(hi)) if is_int
                      else optuna.distributions.FloatDistribution(lo, hi))
            for k, (lo, hi, is_int) in enumerate(dims)}


if __name__ == "__main__":
    sys.exit(main())
