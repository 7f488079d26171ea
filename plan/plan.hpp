#pragma once
// The one plan model is public: it is what the library API (include/shopchimp) hands to
// its callers, so its definition lives with the public headers.
#include "shopchimp/plan.hpp"
