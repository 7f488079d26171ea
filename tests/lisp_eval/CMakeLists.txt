shopchimp_test(lisp_eval_test
  numbers_test.cpp forms_test.cpp functions_test.cpp compiler_test.cpp errors_test.cpp rovers_test.cpp
  corpus_test.cpp fast_paths_test.cpp robustness_test.cpp fork_test.cpp)
target_link_libraries(lisp_eval_test PRIVATE sc_lisp_reader sc_lisp pthread)
# SHOP3's Rovers helper files are fetched for local runs only (never part of the repository).
target_compile_definitions(lisp_eval_test PRIVATE SHOPCHIMP_FETCHED_DIR="${PROJECT_SOURCE_DIR}/../fetched")
