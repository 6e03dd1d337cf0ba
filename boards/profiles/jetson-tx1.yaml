# NVIDIA Jetson TX1 (T210, 4x Cortex-A57, INA3221 0x40 module + 0x42/0x43 carrier).
# Rails, addresses and the "total" rail: the module's L4T device tree. Channels are found by label
# (rail_name_<ch> on L4T <= 32, in<ch>_label on L4T 34+), never by bus or hwmon number.
# period_s is the assumed conversion period where sysfs does not report one (ina3221x).
name: jetson-tx1
description: NVIDIA Jetson TX1 (T210, 4x Cortex-A57, INA3221 0x40 module + 0x42/0x43 carrier)
arch: aarch64
detect:
  device_tree_model: ["Jetson TX1", "jetson_tx1", "p2371-2180"]
clusters:
  - {name: a57, cpus: "0-3", core: cortex-a57}
rails:
  - name: VDD_IN
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 1.3, max_W: 10.0}
  - name: VDD_GPU
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_CPU
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_MUX
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x42, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDD_5V_IO_SYS
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x42, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDD_3V3_SYS
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x42, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDD_3V3_IO
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x43, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDD_1V8_IO
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x43, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
  - name: VDD_M2_IN
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x43, period_s: 0.0066}
    simulate: {idle_W: 0.3, max_W: 3.0}
scope_total:
  rails: [VDD_IN]
  note: module input (VDD_IN); carrier rails not included
