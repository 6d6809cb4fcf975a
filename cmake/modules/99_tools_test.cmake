# The command-line tools against malformed input and bad command lines (issue 15):
# test/tools/bad_inputs_test.cpp runs the real executables on the corpus in test/data/bad/.
if(NOT CATKIN_ENABLE_TESTING)
  return()
endif()
dtpp_gtests(DIR test/tools LIBS dtpp_model nlohmann_json::nlohmann_json)
if(TARGET dtpp_bad_inputs_test)
  add_dependencies(dtpp_bad_inputs_test dtpp_policy dtpp_run dtpp_allocate dtpp_render_tool)
  target_compile_definitions(dtpp_bad_inputs_test PRIVATE
                             DTPP_POLICY_EXE="$<TARGET_FILE:dtpp_policy>"
                             DTPP_RUN_EXE="$<TARGET_FILE:dtpp_run>"
                             DTPP_ALLOCATE_EXE="$<TARGET_FILE:dtpp_allocate>"
                             DTPP_RENDER_EXE="$<TARGET_FILE:dtpp_render_tool>")
endif()
