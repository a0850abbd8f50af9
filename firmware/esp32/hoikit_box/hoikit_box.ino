// hoikit_box: the acquisition box's ESP32 firmware (seed 004 §4, §5.1) — a thin
// sketch around the portable core in firmware/src (docs/firmware.md), which answers
// docs/protocol.md on the USB serial port. Everything the box does is in the core;
// this file only wires the core's Hardware interface to the ESP32's pins.
//
// NOT BUILT BY HOIKIT. hoikit's CMake builds and tests the core on the host
// (hoikit_firmware, hoikit_firmware_test, `hoikit device-sim`); this sketch needs the
// ESP32 Arduino core (>= 3.0: C++17, ledcAttach) and is built with it, e.g.
//   arduino-cli compile --fqbn esp32:esp32:esp32 --library firmware \
//       firmware/esp32/hoikit_box
//   arduino-cli upload -p /dev/ttyUSB0 --fqbn esp32:esp32:esp32 firmware/esp32/hoikit_box
// (firmware/ is an Arduino library: library.properties and src/; Arduino compiles
// only .c/.cpp/.S, which is why the core's sources are .cpp).
//
// Pins (ESP32-WROOM-32 carrier board; the thesis names the parts, not the pins, so
// these are hoikit's wiring — change them here and nowhere else):
//   LED panels, PWM (LEDC, 20 kHz, 12 bit) through one logic-level MOSFET each:
//     left GPIO25, right GPIO26, top GPIO27, front GPIO14
//   Stepper driver (A4988 / DRV8825 class; the thesis' "DRV4988"), 1/16 microstepping
//   of a 200-step motor, direct drive: 3200 steps per gripper revolution:
//     STEP GPIO18, DIR GPIO19, EN GPIO21 (active low), nFAULT GPIO22 (DRV8825 only,
//     active low, pull-up; set kPinFault to -1 for an A4988, which has none)
//   Home switch: GPIO23 to ground, internal pull-up; closed = at home. Mount it so it
//     closes when the gripper reaches home turning in the negative direction.
//   FSRs (Alpha MF01A-N-221-A01, 10 N), each the upper leg of a divider with a
//     10 kOhm resistor to ground, read on ADC1 (ADC2 is unusable with Wi-Fi on):
//     thumb GPIO36 (VP), index GPIO39 (VN), middle GPIO34, pinky GPIO35
//   Camera trigger output (to the cameras' opto-isolated trigger inputs): GPIO13
//
// The FSR calibrations below are placeholders (the simulator's curves): fit A, B and
// R0 per sensor with known weights and put them in kCalibration.
#include <hoikit_firmware.h>

#include <esp_system.h>

namespace {

using namespace hoikit::firmware;

constexpr int kPinLight[kPanels] = {25, 26, 27, 14};
constexpr int kPinStep = 18;
constexpr int kPinDir = 19;
constexpr int kPinEnable = 21;
constexpr int kPinFault = 22;  // -1: no fault output (A4988)
constexpr int kPinHome = 23;
constexpr int kPinForce[kSensors] = {36, 39, 34, 35};
constexpr int kPinTrigger = 13;
constexpr uint32_t kPwmHz = 20000;  // above hearing: no whine from the panels
constexpr uint8_t kPwmBits = 12;
constexpr FsrCalibration kCalibration[kSensors] = {
    {5.0, 1.10, 20}, {4.6, 1.05, 18}, {5.4, 1.15, 22}, {4.8, 1.08, 20}};

class Esp32Hardware : public Hardware {
 public:
  void Setup() {
    for (int i = 0; i < kPanels; ++i) ledcAttach(kPinLight[i], kPwmHz, kPwmBits);
    pinMode(kPinStep, OUTPUT);
    pinMode(kPinDir, OUTPUT);
    pinMode(kPinEnable, OUTPUT);
    digitalWrite(kPinEnable, HIGH);  // disabled until the first motion
    if (kPinFault >= 0) pinMode(kPinFault, INPUT_PULLUP);
    pinMode(kPinHome, INPUT_PULLUP);
    pinMode(kPinTrigger, OUTPUT);
    digitalWrite(kPinTrigger, LOW);
    analogReadResolution(12);
    for (int i = 0; i < kSensors; ++i) analogSetPinAttenuation(kPinForce[i], ADC_11db);
    brown_out_ = esp_reset_reason() == ESP_RST_BROWNOUT;
  }

  uint32_t Millis() override { return millis(); }
  uint32_t Micros() override { return micros(); }
  void EnableMotor(bool enabled) override { digitalWrite(kPinEnable, enabled ? LOW : HIGH); }
  void SetDirection(bool positive) override { digitalWrite(kPinDir, positive ? HIGH : LOW); }
  void Step() override {
    digitalWrite(kPinStep, HIGH);
    delayMicroseconds(3);  // A4988 >= 1 us, DRV8825 >= 1.9 us
    digitalWrite(kPinStep, LOW);
  }
  bool AtHome() override { return digitalRead(kPinHome) == LOW; }
  void ReadForceSensors(uint16_t counts[kSensors]) override {
    for (int i = 0; i < kSensors; ++i) counts[i] = analogRead(kPinForce[i]);
  }
  void SetLight(int panel, uint16_t duty) override {
    ledcWrite(kPinLight[panel], static_cast<uint32_t>(duty) * 4095u / kLightFull);
  }
  void SetTrigger(bool high) override { digitalWrite(kPinTrigger, high ? HIGH : LOW); }
  uint8_t Faults() override {
    uint8_t faults = 0;
    if (kPinFault >= 0 && digitalRead(kPinFault) == LOW) faults |= kFaultDriver;
    if (brown_out_) {
      faults |= kFaultBrownOut;  // reported once; the core latches it
      brown_out_ = false;
    }
    return faults;
  }
  void WriteLine(const char* line, size_t size) override {
    // Never block the loop (steps are due): a line the port cannot take now is lost,
    // as the protocol allows for events; replies are small and the host retries.
    if (Serial.availableForWrite() >= static_cast<int>(size)) {
      Serial.write(reinterpret_cast<const uint8_t*>(line), size);
    }
  }

 private:
  bool brown_out_ = false;
};

Esp32Hardware hardware;
char serial_number[24];

DeviceConfig MakeConfig() {
  DeviceConfig config;
  snprintf(serial_number, sizeof(serial_number), "ESP32-%012llX",
           static_cast<unsigned long long>(ESP.getEfuseMac()));
  config.serial = serial_number;
  config.steps_per_rev = 3200;
  for (int i = 0; i < kSensors; ++i) config.calibration[i] = kCalibration[i];
  return config;
}

Device* device = nullptr;

}  // namespace

void setup() {
  Serial.setTxBufferSize(2048);  // before begin(): replies queue, loop() never waits
  Serial.begin(115200);
  hardware.Setup();
  static Device box(&hardware, MakeConfig());  // static storage: no heap
  device = &box;
  device->Begin();
}

void loop() {
  char buffer[64];
  while (Serial.available() > 0) {
    const int waiting = Serial.available();
    const size_t n = Serial.readBytes(buffer, waiting < 64 ? waiting : 64);
    device->Receive(buffer, n);
  }
  device->Poll();
}
