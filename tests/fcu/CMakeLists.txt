# FCU link: checksums, MSP and MAVLink against catalogue values and documented byte layouts,
# the RC mapping, loopback transports and the safety layer over a real socket.
loong_add_test(fcu_test
  SOURCES crc_test.cpp msp_frame_test.cpp msp_messages_test.cpp mavlink_definitions_test.cpp
          mavlink_frame_test.cpp
  LIBS loong_fcu
  LABELS fcu)
