# layering.includes: every #include of include/, src/ and apps/ against README.md's module table
# (no back-edge, no other module's private header, only Eigen and std in public headers).
# layering.self_contained: no file of the repository names a path outside it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(check includes self-contained)
  string(REPLACE "-" "_" name ${check})
  add_test(NAME layering.${name}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${check}
                   ${PROJECT_SOURCE_DIR})
endforeach()
