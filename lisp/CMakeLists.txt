# Lisp data: values, the heap, the symbol table, numbers and the printer. Readers, the SHOP
# model and the translator need these; none of them needs the evaluator.
shopchimp_library(sc_lisp_values value.cpp printer.cpp hash_table.cpp numbers.cpp)
target_link_libraries(sc_lisp_values PUBLIC sc_support fmt::fmt)

# The evaluator for SHOP's Lisp subset: the interpreter, the form compiler and the builtins.
shopchimp_library(sc_lisp
  interpreter.cpp compiler.cpp nodes.cpp compiler_forms.cpp compiler_bindings.cpp
  compiler_places.cpp compiler_loops.cpp compiler_quasiquote.cpp
  builtins_numbers.cpp builtins_lists.cpp builtins_sequences.cpp builtins_data.cpp format.cpp)
target_link_libraries(sc_lisp PUBLIC sc_lisp_values sc_support fmt::fmt)
