# populated by its owners
add_subdirectory(loader)
