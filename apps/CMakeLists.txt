add_executable(scole-sim scole-sim/main.cpp)
target_link_libraries(scole-sim PRIVATE scole::scole)
scole_target_warnings(scole-sim)
install(TARGETS scole-sim RUNTIME DESTINATION bin)
