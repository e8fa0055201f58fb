# libFuzzer targets, one per reader of user input (tools/fuzz.sh runs them; docs/RELIABILITY.md
# has the figures). Built only with -DFLYER_FUZZ=ON and clang, normally with
# -DFLYER_SANITIZE=address,undefined.
set(FLYER_FUZZ_TARGETS
  genome:flyer_model
  species:flyer_model
  recording:flyer_recording
  checkpoint:flyer_evolve
  run_config:flyer_evolve
  index_csv:flyer_jobs
  flight_options:flyer_model
  options:flyer_cli
  media_tags:flyer_video
)
foreach(entry ${FLYER_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_compile_options(fuzz_${name} PRIVATE ${FLYER_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# Every seed and every input that once crashed (fuzz/regressions/TARGET/), run once through
# its target: the crashes found stay fixed. Labelled unit, so CI's sanitizer pass runs them.
foreach(entry ${FLYER_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  add_test(NAME fuzz.${name}.inputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_inputs.sh $<TARGET_FILE:fuzz_${name}> ${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz.${name}.inputs PROPERTIES LABELS unit)
endforeach()
