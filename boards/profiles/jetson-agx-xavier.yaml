# NVIDIA Jetson AGX Xavier (T194, 8x Carmel, INA3221 0x40/0x41, no input rail).
# Rails, addresses and the "total" rail: the module's L4T device tree. Channels are found by label
# (rail_name_<ch> on L4T <= 32, in<ch>_label on L4T 34+), never by bus or hwmon number.
# period_s is the assumed conversion period where sysfs does not report one (ina3221x).
name: jetson-agx-xavier
description: NVIDIA Jetson AGX Xavier (T194, 8x Carmel, INA3221 0x40/0x41, no input rail)
arch: aarch64
detect:
  device_tree_model: ["Jetson-AGX", "Jetson AGX Xavier", "p2972"]
clusters:
  - {name: carmel, cpus: "0-7", core: carmel}
rails:
  - name: GPU
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: CPU
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: SOC
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
      - {driver: ina3221-hwmon, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: CV
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x41, period_s: 0.0066}
      - {driver: ina3221-hwmon, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDDRQ
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x41, period_s: 0.0066}
      - {driver: ina3221-hwmon, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: SYS5V
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x41, period_s: 0.0066}
      - {driver: ina3221-hwmon, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
scope_total:
  rails: [GPU, CPU, SOC, CV, VDDRQ, SYS5V]
  note: "sum of the six module rails (there is no input rail)"
