# libFuzzer harnesses, one per reader (configured by `make fuzz` with clang
# and -DGRASPTUNE_FUZZ=ON; every library is then built with coverage,
# AddressSanitizer and UndefinedBehaviorSanitizer).
foreach(name archive hdf5 gltf png options)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE gt_cli grasptune_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The grasp table reader needs only the grasp stage.
add_executable(fuzz_grasp_table grasp_table_fuzz.cpp)
target_link_libraries(fuzz_grasp_table PRIVATE gt_grasp grasptune_warnings)
target_link_options(fuzz_grasp_table PRIVATE -fsanitize=fuzzer)
