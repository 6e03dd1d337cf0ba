# Hardkernel ODROID-XU4: same SoC and clusters as the XU3, but no INA231 on the board
# (the XU3-Lite has none either): energy needs an external meter (SmartPower, Joulescope) with
# --gpio-marker and `slamperf power import`.
name: odroid-xu4
description: Hardkernel ODROID-XU4 (Exynos5422, 4x A7 + 4x A15, no power sensors)
arch: armhf
detect:
  device_tree_model: ["Odroid XU4", "ODROID-XU4"]
clusters:
  - {name: little, cpus: "0-3", core: cortex-a7}
  - {name: big, cpus: "4-7", core: cortex-a15}
rails: []
scope_total:
  rails: []
  note: no on-board sensors; use an external meter
