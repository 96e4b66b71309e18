add_subdirectory(examples)
add_subdirectory(dcol)
add_subdirectory(tapes)
