find_package(GTest REQUIRED)

add_executable(flyer_tests
  test_aero.cpp
  test_controller.cpp
  test_core.cpp
  test_development.cpp
  test_evolution.cpp
  test_experiments.cpp
  test_fitness.cpp
  test_genetics.cpp
  test_flight.cpp
  test_frame_writers.cpp
  test_genome_io.cpp
  test_power_curve.cpp
  test_recording.cpp
  test_substeps.cpp
  test_integrator.cpp
  test_movie_time.cpp
  test_yuv.cpp
  test_render.cpp
  test_helpers.cpp
  test_jobs.cpp
  image_compare.cpp
)
target_link_libraries(flyer_tests PRIVATE flyer_jobs flyer_gl flyer_experiments GTest::gtest_main)
target_compile_options(flyer_tests PRIVATE ${FLYER_WARNINGS})
target_compile_definitions(flyer_tests PRIVATE
  FLYER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FLYER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FLYER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
include(GoogleTest)
# Labels: unit (GoogleTest), slow (the GoogleTest tests over about 5 s in a Release build,
# which CI's sanitizer pass skips: ctest -L unit), cli (end-to-end), style, and shipping: the
# shipped creatures' full flights (the shipping rule and the reference flights, two cores for
# about two minutes) and the first runs' creatures flown as docs/RESULTS.md says, which
# tools/test.sh runs once after the rest, the fast suite (ctest -LE shipping). The fast suite
# holds the shipped creatures' pins (cli.test_pins).
set(FLYER_SLOW_TESTS
  "Evolution.SameSeedSameRunWithOneTwoAndFourThreads:Evolution.AShortRealRunImproves:\
Checkpoint.RoundTripRestoresTheWholeState:BestCreatures.FittestFirstAndDistinctDesigns:\
Integrator.CorrectedAndMidpointAtTwoSubstepsAreCloserToTheFineFlightThanExplicit")
# The first runs' creatures (tests/data) flown as docs/RESULTS.md says they fly, and the
# level-bred and shipped M1's and H1's 120 s flights banked and rolled: with the shipped
# creatures' flights, after the fast suite.
set(FLYER_SHIPPING_TESTS
  "Shipped/*:Disturbance.ATinyRollCrashesTheLevelBredM1AndDiesAwayOnTheShippedM1AndH1:\
Evaluation.ABankedLaunchShowsTheSpiralThatALevelOneHides")
gtest_discover_tests(flyer_tests TEST_FILTER "-${FLYER_SLOW_TESTS}:${FLYER_SHIPPING_TESTS}"
                     PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
gtest_discover_tests(flyer_tests TEST_FILTER "${FLYER_SLOW_TESTS}" PROPERTIES LABELS slow COST 15
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(flyer_tests TEST_FILTER "${FLYER_SHIPPING_TESTS}" PROPERTIES LABELS shipping
                     COST 15 DISCOVERY_TIMEOUT 60)

# An AddressSanitizer build's leak check at exit survives a dlopen'd library's thread-local
# block wherever the heap puts it (tests/sanitizer/dynamic_tls.sh): Mesa is dlopen'd.
if(FLYER_SANITIZE MATCHES "address")
  add_library(dtls_library MODULE sanitizer/dtls_library.cpp)
  add_executable(dtls_probe sanitizer/dtls_probe.cpp)
  target_link_libraries(dtls_probe PRIVATE ${CMAKE_DL_LIBS})
  target_compile_options(dtls_probe PRIVATE ${FLYER_WARNINGS})
  target_compile_options(dtls_library PRIVATE ${FLYER_WARNINGS})
  add_dependencies(flyer_tests dtls_probe dtls_library)
  add_test(NAME sanitizer.leak_check_survives_dynamic_tls_at_page_offset_16
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/dynamic_tls.sh
                   $<TARGET_FILE:dtls_probe> $<TARGET_FILE:dtls_library>)
  set_tests_properties(sanitizer.leak_check_survives_dynamic_tls_at_page_offset_16
                       PROPERTIES LABELS unit)
endif()

# End-to-end tests of the flyer program on real inputs. The longest (seconds in a Release build
# on 2 cores) are given as their COST, so that a clean clone, which has no CTest timing data
# yet, starts them first instead of ending the run on them (about a minute's tail in CI).
set(FLYER_LONG_CLI_TESTS test_figures:100 test_mpi:70 test_evolve_resume:35 test_info:21
    test_report:40 test_movies:20 test_shipped_qualify:170 test_shipped_converge:20 test_render:15 test_simulate:12
    test_progress:12)
# A sanitizer build runs slower (2026-12-17, on 2 cores: the CLI tests took 1,525 s of CPU under
# ASan+UBSan and 701 under TSan against 414 in Release; test_evolve_resume 326 s against 67, and
# more on a loaded machine), so its limits are six times the Release build's.
set(FLYER_TIMEOUT_SCALE 1)
if(FLYER_SANITIZE)
  set(FLYER_TIMEOUT_SCALE 6)
endif()
math(EXPR FLYER_CLI_TIMEOUT "600 * ${FLYER_TIMEOUT_SCALE}")
math(EXPR FLYER_SOAK_TIMEOUT "900 * ${FLYER_TIMEOUT_SCALE}")
file(GLOB FLYER_CLI_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${FLYER_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND bash ${script} $<TARGET_FILE:flyer> ${PROJECT_SOURCE_DIR})
  set(cost 5)
  foreach(entry ${FLYER_LONG_CLI_TESTS})
    if(entry MATCHES "^${name}:([0-9]+)$")
      set(cost ${CMAKE_MATCH_1})
    endif()
  endforeach()
  # A test that cannot run here exits 77 and says why: skipped, not passed (tools/test.sh
  # then fails if this machine could have run it).
  set(labels cli)
  if(name STREQUAL "test_shipped_qualify")
    set(labels "cli;shipping")
  endif()
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT ${FLYER_CLI_TIMEOUT} LABELS "${labels}"
                                              COST ${cost} SKIP_RETURN_CODE 77)
endforeach()
# The shipped creatures' qualify flights, kept for shipped.same_flights_as_the_reference, which
# compares them with the reference instead of flying them again.
set(FLYER_SHIPPED_QUALIFY_JSON ${CMAKE_CURRENT_BINARY_DIR}/shipped_qualify.json)
set_tests_properties(cli.test_shipped_qualify PROPERTIES
                     ENVIRONMENT FLYER_QUALIFY_JSON=${FLYER_SHIPPED_QUALIFY_JSON}
                     FIXTURES_SETUP shipped_qualify_flights)

# Our sources follow the checked-in .clang-format (tools/bootstrap.sh installs clang-format).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE FLYER_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
       ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.h
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h
       ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.h
       ${PROJECT_SOURCE_DIR}/fuzz/*.cpp ${PROJECT_SOURCE_DIR}/fuzz/*.h)
  add_test(NAME SourcesAreClangFormatted
           COMMAND ${CLANG_FORMAT} --dry-run --Werror ${FLYER_SOURCES}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(SourcesAreClangFormatted PROPERTIES LABELS style)
endif()

# The docs describe the product, not how the work went (tools/docs_story.py's patterns).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  file(GLOB FLYER_DOCS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
  add_test(NAME DocsTellTheProductNotTheWork
           COMMAND ${Python3_EXECUTABLE} tools/docs_story.py README.md ${FLYER_DOCS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(DocsTellTheProductNotTheWork PROPERTIES LABELS style)
  # Every reference to a doc's section in the docs and in code comments (the doc's name and the
  # heading's title in quotes, or the title alone in a doc) names a heading that exists
  # (tools/docs_refs.py).
  file(GLOB_RECURSE FLYER_REFERRING CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
       ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.h
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h
       ${PROJECT_SOURCE_DIR}/tests/*.txt ${PROJECT_SOURCE_DIR}/tests/cli/*.sh
       ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.sh
       ${PROJECT_SOURCE_DIR}/tools/*.sh ${PROJECT_SOURCE_DIR}/tools/*.py)
  add_test(NAME DocsReferencesNameHeadings
           COMMAND ${Python3_EXECUTABLE} tools/docs_refs.py README.md ${FLYER_DOCS} ${FLYER_REFERRING}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(DocsReferencesNameHeadings PROPERTIES LABELS style)
  # docs/RESULTS.md's disturbance tables hold M1-M4's rows as the program flies them today
  # (tools/disturbance_table.py: the article's pitch and roll experiments).
  add_test(NAME docs.disturbance_tables_are_current
           COMMAND ${Python3_EXECUTABLE} tools/disturbance_table.py --flyer $<TARGET_FILE:flyer>
                   --check docs/RESULTS.md assets/creatures/medium/M1.json
                   assets/creatures/medium/M2.json assets/creatures/medium/M3.json
                   assets/creatures/medium/M4.json
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.disturbance_tables_are_current PROPERTIES LABELS "cli;shipping" COST 10
                       ENVIRONMENT FLYER_ASSETS=${PROJECT_SOURCE_DIR}/assets
                       TIMEOUT ${FLYER_CLI_TIMEOUT})
endif()

# The shipped creatures flown at the default against their reference flights (the explicit
# step at four times its sub-steps; docs/RESULTS.md, "The same flights"), 45 s and 120 s each,
# by SPEC section 7's criterion. tests/reference_flights.cpp says how the data was made. The
# flights cli.test_shipped_qualify flew (S1-S4, M1-M4, H1-H4: the same ones) come from it; the
# hand-designed gliders and flappers are flown here.
add_executable(reference_flights reference_flights.cpp)
target_link_libraries(reference_flights PRIVATE flyer_evolve)
target_compile_options(reference_flights PRIVATE ${FLYER_WARNINGS})
file(GLOB FLYER_SHIPPED_GENOMES RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/assets/creatures/*/*.json)
# The four known to differ (docs/RESULTS.md, "The same flights"): the hand-designed flappers'
# crashes, which issue 10's explicit default misses as well (the heavy one's by 2.3% of
# fitness), and the medium flapper's slow sink over 45 s at two sub-steps.
set(FLYER_KNOWN_DIFFERENCES
    heavy/flapper.json:evaluation heavy/flapper.json:cruise medium/flapper.json:evaluation
    medium/flapper.json:cruise)
set(FLYER_KNOWN_ARGS)
foreach(k ${FLYER_KNOWN_DIFFERENCES})
  list(APPEND FLYER_KNOWN_ARGS --known assets/creatures/${k})
endforeach()
add_test(NAME shipped.same_flights_as_the_reference
         COMMAND reference_flights --compare tests/data/reference_flights.jsonl --threads 2
                 --flights ${FLYER_SHIPPED_QUALIFY_JSON} ${FLYER_KNOWN_ARGS}
                 ${FLYER_SHIPPED_GENOMES}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(shipped.same_flights_as_the_reference PROPERTIES LABELS "cli;shipping" COST 10
                     ENVIRONMENT FLYER_ASSETS=${PROJECT_SOURCE_DIR}/assets
                     FIXTURES_REQUIRED shipped_qualify_flights
                     TIMEOUT ${FLYER_CLI_TIMEOUT})

# Soak and faults (tests/soak/, docs/RELIABILITY.md): the short forms run here, the long ones
# through tests/soak/run.sh --long.
add_executable(soak_random_genomes soak/random_genomes.cpp)
target_link_libraries(soak_random_genomes PRIVATE flyer_evolve)
target_compile_options(soak_random_genomes PRIVATE ${FLYER_WARNINGS})
add_test(NAME soak.random_genomes COMMAND soak_random_genomes 20 1)
foreach(entry kill_resume:5 batch_kill:2 faults:0 interrupt:4)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 script)
  list(GET parts 1 count)
  add_test(NAME soak.${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak/${script}.sh $<TARGET_FILE:flyer>
                   ${PROJECT_SOURCE_DIR} ${count})
endforeach()
set_tests_properties(soak.random_genomes soak.kill_resume soak.batch_kill soak.faults soak.interrupt
                     PROPERTIES LABELS soak TIMEOUT ${FLYER_SOAK_TIMEOUT} COST 30
                                SKIP_RETURN_CODE 77)
