// The out-of-line part of the fmt library, compiled from its installed headers for a static
// shopchimp program (SHOPCHIMP_STATIC_PROGRAM, docs/hddl.md "Start-up"): Debian ships fmt as a
// shared library only, and a program that loads libfmt.so also loads libstdc++.so and pays
// their symbol look-ups at every start.
//
// Without FMT_HEADER_ONLY, fmt/format-inl.h defines its non-template functions here once; the
// templates that fmt/format.h declares `extern template` for char are instantiated below.
// Only the char versions are used in this project; a wchar_t one would fail to link.
#include <fmt/format-inl.h>

#if FMT_VERSION / 10000 != 9
#error "support/fmt_library.cpp instantiates the templates of fmt 9; turn SHOPCHIMP_STATIC_PROGRAM off"
#endif

FMT_BEGIN_NAMESPACE
namespace detail {
template FMT_API auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template FMT_API auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;
template FMT_API locale_ref::locale_ref(const std::locale& loc);
template FMT_API auto locale_ref::get<std::locale>() const -> std::locale;
template FMT_API auto thousands_sep_impl(locale_ref) -> thousands_sep_result<char>;
template FMT_API auto decimal_point_impl(locale_ref) -> char;
template FMT_API void buffer<char>::append(const char*, const char*);
template FMT_API void vformat_to(buffer<char>&, string_view, basic_format_args<FMT_BUFFER_CONTEXT(char)>, locale_ref);
}  // namespace detail
FMT_END_NAMESPACE
