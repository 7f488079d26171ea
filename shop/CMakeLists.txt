# populated by its owners
add_subdirectory(model)
add_subdirectory(loader)
add_subdirectory(engine)
add_subdirectory(causal)
add_subdirectory(hddl)
