# The SHOP hot path of the Lisp evaluator: compiled eval / call / assign expressions.
add_executable(lisp_eval_bench lisp_eval_bench.cpp)
target_link_libraries(lisp_eval_bench PRIVATE sc_lisp sc_parsers benchmark::benchmark)
shopchimp_warnings(lisp_eval_bench)
target_compile_definitions(lisp_eval_bench PRIVATE SHOPCHIMP_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
