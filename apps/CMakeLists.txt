add_executable(scole-sim scole-sim/main.cpp scole-sim/progress_bar.cpp scole-sim/stop_signal.cpp)
target_link_libraries(scole-sim PRIVATE scole::scole)
scole_target_warnings(scole-sim)
install(TARGETS scole-sim RUNTIME DESTINATION bin)
