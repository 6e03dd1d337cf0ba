# Hardkernel ODROID-XU3: Exynos5422, 4x Cortex-A7 (cpu0-3, "KFC") + 4x Cortex-A15 (cpu4-7),
# four TI INA231 monitors (10 mOhm shunts). Vendor kernels (3.4/3.10) expose them
# through the INA231 driver (disabled at boot, 263.8 ms per value); mainline through ina2xx hwmon.
name: odroid-xu3
description: Hardkernel ODROID-XU3 (Exynos5422, 4x A7 + 4x A15, 4x INA231)
arch: armhf
detect:
  device_tree_model: ["Odroid XU3", "ODROID-XU3"]
  # Vendor kernels boot the XU4 and the XU3-Lite with the XU3 device tree: no sensor = those.
  without_sensors: odroid-xu4
clusters:
  - {name: little, cpus: "0-3", core: cortex-a7}
  - {name: big, cpus: "4-7", core: cortex-a15}
rails:
  - name: A15
    unit: W
    description: VDD_ARM, the A15 "big" cluster
    sensors:
      - {driver: ina231-vendor, address: 0x40, period_s: 0.263808}
      - {driver: ina231-hwmon, address: 0x40}
    simulate: {idle_W: 0.35, max_W: 5.8}
  - name: A7
    unit: W
    description: VDD_KFC, the A7 "LITTLE" cluster
    sensors:
      - {driver: ina231-vendor, address: 0x45, period_s: 0.263808}
      - {driver: ina231-hwmon, address: 0x45}
    simulate: {idle_W: 0.05, max_W: 0.6}
  - name: GPU
    unit: W
    description: VDD_G3D, Mali-T628
    sensors:
      - {driver: ina231-vendor, address: 0x44, period_s: 0.263808}
      - {driver: ina231-hwmon, address: 0x44}
    simulate: {idle_W: 0.08, max_W: 0.1}
  - name: MEM
    unit: W
    description: VDD_MEM, DRAM
    sensors:
      - {driver: ina231-vendor, address: 0x41, period_s: 0.263808}
      - {driver: ina231-hwmon, address: 0x41}
    simulate: {idle_W: 0.12, max_W: 0.45}
scope_total:
  rails: [A15, A7, GPU, MEM]
  note: SoC rails only (A15 + A7 + GPU + DRAM), not the whole board
