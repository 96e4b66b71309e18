foreach(example brachistochrone validation_problems)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE dcol dcol_warnings)
endforeach()
