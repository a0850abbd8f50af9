// The acquisition box's firmware core (docs/firmware.md): include this one header.
// It is also the name Arduino's library detector looks for when the ESP32 sketch
// includes it (firmware/ is an Arduino library: library.properties, src/).
#pragma once

#include "hoikit_fw/crc16.h"
#include "hoikit_fw/device.h"
#include "hoikit_fw/force_calibration.h"
#include "hoikit_fw/hardware.h"
#include "hoikit_fw/line_frame.h"
#include "hoikit_fw/line_reader.h"
#include "hoikit_fw/motion_profile.h"
#include "hoikit_fw/request.h"
