# Any Linux machine without a device tree we know: RAPL through powercap and hwmon power or
# energy attributes, named after what the kernel reports. Clusters come from hwloc.
name: linux-host
description: Generic Linux host (powercap/RAPL, hwmon)
detect:
  fallback: true
clusters: []
rails: []
discover:
  - {driver: powercap}
  - {driver: hwmon}
scope_total:
  rails: []          # empty: every discovered rail that has no parent (packages)
  note: top-level RAPL packages (CPU package incl. cores/uncore), not the whole machine
