# FCU link: checksums, MSP and MAVLink against catalogue values and documented byte layouts,
# the RC mapping, loopback transports and the safety layer over a real socket.
loong_add_test(fcu_test
  SOURCES crc_test.cpp msp_frame_test.cpp msp_messages_test.cpp mavlink_definitions_test.cpp
          mavlink_frame_test.cpp rc_mapping_test.cpp thrust_table_file_test.cpp
  LIBS loong_fcu
  LABELS fcu)
# The npm MAVLink oracle (node-mavlink, installed by tests/fcu/oracle/install.sh into the build
# tree on first use); skipped when node is missing.
loong_add_test(fcu_mavlink_oracle_test
  SOURCES mavlink_oracle_test.cpp
  LIBS loong_fcu nlohmann_json::nlohmann_json
  LABELS fcu)
# Loopback sockets and a pseudo-terminal (real file descriptors, hang-guarded polls).
loong_add_test(fcu_io_test
  SOURCES transport_test.cpp
  LIBS loong_fcu
  LABELS fcu)
# The safety layer: watchdog and guard on an injected clock; MspFcuLink against a fake
# Betaflight over loopback TCP and UDP.
loong_add_test(fcu_link_test
  SOURCES fcu_link_test.cpp mavlink_link_test.cpp
  LIBS loong_fcu
  LABELS fcu)
# The parsers' libFuzzer targets are tests/fuzz's `msp` and `mavlink` (fuzz_replay.* here,
# fuzz_smoke.* in the clang fuzz build).
