# What the library API and the shopchimp program share: the SHOP session, SHOP plans in the
# plan model, CHIMP options, plan validation.
shopchimp_library(sc_api
  chimp_settings.cpp
  plan_actions.cpp
  plan_validation.cpp
  shop_plan_model.cpp
  shop_session.cpp
)
target_link_libraries(sc_api PUBLIC sc_shop sc_shop_loader sc_chimp sc_translators sc_plan sc_lisp_reader sc_lisp sc_lisp_values sc_support fmt::fmt)

# The library API (include/shopchimp): one shared library whose only exported symbols are
# the public headers' (the engines inside are hidden), so that a program built against the
# installed headers needs nothing else.
add_library(shopchimp_lib SHARED boundary.cpp chimp_api.cpp plan_api.cpp shop_api.cpp)
add_library(shopchimp::shopchimp ALIAS shopchimp_lib)
set_target_properties(shopchimp_lib PROPERTIES
  OUTPUT_NAME shopchimp
  EXPORT_NAME shopchimp
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(shopchimp_lib PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shopchimp_lib PRIVATE sc_api sc_shop_causal sc_chimp sc_translators sc_plan sc_support fmt::fmt)
target_link_options(shopchimp_lib PRIVATE -Wl,--exclude-libs,ALL)
target_compile_features(shopchimp_lib PUBLIC cxx_std_20)
shopchimp_warnings(shopchimp_lib)

include(CMakePackageConfigHelpers)
install(TARGETS shopchimp_lib EXPORT shopchimpTargets COMPONENT library
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/shopchimp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT library)
install(EXPORT shopchimpTargets NAMESPACE shopchimp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shopchimp
  COMPONENT library)
configure_package_config_file(shopchimpConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/shopchimpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shopchimp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shopchimpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shopchimpConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/shopchimpConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shopchimp COMPONENT library)
