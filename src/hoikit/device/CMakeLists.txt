# `hoikit device-sim`: the firmware core (firmware/, outside the layers) on simulated
# hardware that feels the box world's grasp (sim), on a pseudo-terminal with injected
# link faults. Layer 7, beside the acquisition library that talks to it.
hoikit_library(device LAYER 7
  SOURCES device_grasp.cc device_pty.cc device_link.cc device_sim_hardware.cc
          device_sim.cc
  DEPS sim
  EXTERNAL hoikit_firmware)

hoikit_test(device
  SOURCES device_grasp_test.cc device_link_test.cc device_sim_test.cc device_port.cc
  DEPS device testing)
