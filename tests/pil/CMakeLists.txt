# Processor-in-the-loop: the SLCAN transport's host unit tests (label unit). The closed-loop
# PIL test itself needs the cross-compiled image and is registered by the qemu preset's tree
# (platform/qemu-netduinoplus2/CMakeLists.txt, label pil).
# The SLCAN codec itself is tested with the other codecs (tests/protocol).
twip_add_test(slcan_tests LABEL unit
  SOURCES
    slcan_line_reader_test.cpp
    slcan_can_bus_test.cpp
  LIBS twip_firmware)
