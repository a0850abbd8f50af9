# The acquisition box from the host: the device protocol's client over a serial port
# (libserialport), and the camera sources (OpenCV VideoCapture devices, folder replay)
# behind one interface. The simulator's virtual cameras render a synthetic world, so
# they live with the stages (pipeline/acquire_sim_cameras.h).
hoikit_library(acquire LAYER 5
  SOURCES crc16.cc protocol_line.cc serial_transport.cc device_types.cc
          device_client.cc device_requests.cc
          camera_capture.cc dropped_frames.cc opencv_camera.cc folder_camera.cc
          frame_stream.cc frame_prefetch.cc
  DEPS io_base
  EXTERNAL PkgConfig::SERIALPORT opencv_core opencv_imgproc opencv_videoio fmt::fmt)

# A fake box on a pseudo-terminal, for the tests of every layer above.
hoikit_test_library(acquire_testing
  SOURCES testing/fake_box_device.cc testing/test_video.cc
  DEPS acquire)

hoikit_test(acquire
  SOURCES crc16_test.cc protocol_line_test.cc device_client_test.cc
          camera_capture_test.cc frame_stream_test.cc
  DEPS acquire acquire_testing testing)
