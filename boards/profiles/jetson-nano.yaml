# NVIDIA Jetson Nano 4GB (T210, 4x Cortex-A57, INA3221 0x40; the 2GB has none).
# Rails, addresses and the "total" rail: the module's L4T device tree. Channels are found by label
# (rail_name_<ch> on L4T <= 32, in<ch>_label on L4T 34+), never by bus or hwmon number.
# period_s is the assumed conversion period where sysfs does not report one (ina3221x).
name: jetson-nano
description: NVIDIA Jetson Nano 4GB (T210, 4x Cortex-A57, INA3221 0x40; the 2GB has none)
arch: aarch64
detect:
  device_tree_model: ["Jetson Nano", "jetson-nano", "p3450"]
clusters:
  - {name: a57, cpus: "0-3", core: cortex-a57}
rails:
  - name: POM_5V_IN
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 1.2, max_W: 7.0}
  - name: POM_5V_GPU
    unit: W
    parent: POM_5V_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: POM_5V_CPU
    unit: W
    parent: POM_5V_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
scope_total:
  rails: [POM_5V_IN]
  note: module 5 V input (POM_5V_IN)
