# The FCU link: MSP and MAVLink framing and messages, RC mapping, transports and the safety
# layer (arming, watchdog, setpoint guard). No dependency on the solver or the simulator.
# Headers are included as "fcu/<name>.hpp".
add_library(loong_fcu
  betaflight_rates.cpp
  command_watchdog.cpp
  fd_stream.cpp
  mavlink_frame.cpp
  mavlink_link.cpp
  mavlink_messages.cpp
  msp_frame.cpp
  msp_link.cpp
  msp_messages.cpp
  rc_map.cpp
  serial_transport.cpp
  setpoint_guard.cpp
  sitl_server.cpp
  socket_util.cpp
  stick_mapping.cpp
  tcp_transport.cpp
  thrust_curve.cpp
  thrust_table_file.cpp
  transport.cpp
  udp_transport.cpp
)
target_include_directories(loong_fcu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
loong_warnings(loong_fcu)
