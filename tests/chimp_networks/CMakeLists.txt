shopchimp_test(chimp_networks_test
  allen_test.cpp
  relation_files_test.cpp
  stn_random_test.cpp
  stn_test.cpp
  symbolic_test.cpp
)
target_link_libraries(chimp_networks_test PRIVATE sc_chimp)
