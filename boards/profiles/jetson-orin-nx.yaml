# NVIDIA Jetson Orin NX (T234, 8x Cortex-A78AE, INA3221 0x40).
# Rails, addresses and the "total" rail: the module's L4T device tree. Channels are found by label
# (rail_name_<ch> on L4T <= 32, in<ch>_label on L4T 34+), never by bus or hwmon number.
# period_s is the assumed conversion period where sysfs does not report one (ina3221x).
name: jetson-orin-nx
description: NVIDIA Jetson Orin NX (T234, 8x Cortex-A78AE, INA3221 0x40)
arch: aarch64
detect:
  device_tree_model: ["Jetson Orin NX", "p3767-0000", "p3767-0001"]
clusters:
  - {name: a78ae, cpus: "0-7", core: cortex-a78ae}
rails:
  - name: VDD_IN
    unit: W
    sensors:
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 1.3, max_W: 10.0}
  - name: VDD_CPU_GPU_CV
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_SOC
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
scope_total:
  rails: [VDD_IN]
  note: module input (VDD_IN)
