# flyer_recording: flight recordings, their files and CSV, and flight summaries: what the
# renderer and the experiments read. No ODE, no GL, no libav.
add_library(flyer_recording STATIC
  flight_sample.cpp
  flight_summary.cpp
  recording_csv.cpp
  recording_io.cpp
  recording_start.cpp
)
target_link_libraries(flyer_recording PUBLIC flyer_model)
target_compile_options(flyer_recording PRIVATE ${FLYER_WARNINGS})
