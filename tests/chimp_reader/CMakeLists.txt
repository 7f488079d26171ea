shopchimp_test(chimp_reader_test
  corpus_test.cpp
  errors_test.cpp
  restaurant_test.cpp
  test_support.cpp
)
target_link_libraries(chimp_reader_test PRIVATE sc_chimp sc_chimp_reader)
