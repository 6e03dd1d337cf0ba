# Sourced by run-tests.sh and run-cross-tests.sh: runs the parts of a CI run, times each and
# prints the times at the end, so a slow part shows in the log.
declare -a timings
part() {  # part <name> <command...>: runs and times one part, stops on failure
  local name=$1; shift
  local t0=$SECONDS
  echo "=== [$name] $*"
  "$@"
  timings+=("$name: $((SECONDS - t0)) s")
}
print_timings() {  # print_timings <title>
  echo "=== $1"
  printf '  %s\n' "${timings[@]}"
}
