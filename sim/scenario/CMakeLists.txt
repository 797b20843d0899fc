# ajar::scenario: tasks drawn at random (random_mechanism.h) from portable random numbers
# (portable_random.h) and ranges read from a file (random_mechanism_ranges.h,
# worlds/random_mechanisms.yaml): the same seed gives the same mechanism on every machine.
ajar_add_layer(scenario
  SOURCES
    src/portable_random.cpp
    src/random_mechanism.cpp
    src/random_mechanism_ranges.cpp
    src/draw.cpp
    src/checks.cpp
    src/describe.cpp
    src/text.cpp
  PUBLIC ajar::config ajar::robot ajar::geometry ajar::controller)
# A random mechanism's draw must come out the same on every machine: no fused multiply-add in any
# file of the target (the draw, its checks, and the inline arithmetic of src/portable_math.h that
# they share), so a file added here cannot miss it.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ajar_scenario PRIVATE -ffp-contract=off)
endif()
