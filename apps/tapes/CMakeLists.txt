add_executable(dcol_write_tapes write_tapes.cpp)
target_link_libraries(dcol_write_tapes PRIVATE dcol dcol_warnings)
add_custom_target(write_tapes
  COMMAND dcol_write_tapes ${PROJECT_SOURCE_DIR}
  COMMENT "Writing the compiled tapes of the shipped models")
