# NVIDIA Jetson TX2 (T186, 2x Denver2 + 4x Cortex-A57, INA3221 0x40/0x41).
# Rails, addresses and the "total" rail: the module's L4T device tree. Channels are found by label
# (rail_name_<ch> on L4T <= 32, in<ch>_label on L4T 34+), never by bus or hwmon number.
# period_s is the assumed conversion period where sysfs does not report one (ina3221x).
name: jetson-tx2
description: NVIDIA Jetson TX2 (T186, 2x Denver2 + 4x Cortex-A57, INA3221 0x40/0x41)
arch: aarch64
detect:
  device_tree_model: ["Jetson TX2", "jetson-tx2", "p2771", "quill"]
clusters:
  - {name: little, cpus: "0,3-5", core: cortex-a57}
  - {name: big, cpus: "1-2", core: denver2}
rails:
  - name: VDD_IN
    unit: W
    sensors:
      - {driver: ina3221x-iio, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 1.3, max_W: 10.0}
  - name: VDD_SYS_CPU
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_SYS_DDR
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x41, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_SYS_GPU
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_SYS_SOC
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
  - name: VDD_4V0_WIFI
    unit: W
    parent: VDD_IN
    sensors:
      - {driver: ina3221x-iio, address: 0x40, period_s: 0.0066}
    simulate: {idle_W: 0.2, max_W: 2.5}
scope_total:
  rails: [VDD_IN]
  note: module input (VDD_IN)
