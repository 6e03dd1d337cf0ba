# NVIDIA Jetson AGX Orin (T234, 12x Cortex-A78AE, INA3221 0x40/0x41, no input rail).
# Rails, addresses and the "total" rail: the module's L4T device tree. Channels are found by label
# (rail_name_<ch> on L4T <= 32, in<ch>_label on L4T 34+), never by bus or hwmon number.
# period_s is the assumed conversion period where sysfs does not report one (ina3221x).
name: jetson-agx-orin
description: NVIDIA Jetson AGX Orin (T234, 12x Cortex-A78AE, INA3221 0x40/0x41, no input rail)
arch: aarch64
detect:
  device_tree_model: ["Jetson AGX Orin", "p3701"]
clusters:
  - {name: a78ae, cpus: "0-11", core: cortex-a78ae}
rails:
  - name: VDD_GPU_SOC
    unit: W
    sensors:
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDD_CPU_CV
    unit: W
    sensors:
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VIN_SYS_5V0
    unit: W
    sensors:
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDDQ_VDD2_1V8AO
    unit: W
    sensors:
      - {driver: ina3221-hwmon, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
scope_total:
  rails: [VDD_GPU_SOC, VDD_CPU_CV, VIN_SYS_5V0, VDDQ_VDD2_1V8AO]
  note: module rails only, no input rail (carrier not measured)
