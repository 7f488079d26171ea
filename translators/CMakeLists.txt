shopchimp_library(sc_translators shop_forms.cpp shop_to_chimp.cpp)
target_link_libraries(sc_translators PUBLIC sc_lisp sc_plan sc_support fmt::fmt)
