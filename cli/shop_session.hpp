#pragma once
// The SHOP session is api/shop_session.hpp (the library API loads files the same way);
// compare_pipelines.cpp names it from here.
#include "api/shop_session.hpp"

namespace sc::cli {
using api::ShopSession;
}  // namespace sc::cli
