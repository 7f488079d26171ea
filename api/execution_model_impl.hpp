#pragma once
// What a shopchimp::ExecutionModel holds: the model the post-passes and the translator read.
#include "plan/execution_model.hpp"
#include "shopchimp/shopchimp.hpp"

struct shopchimp::ExecutionModel::Impl {
  sc::plan::ExecutionModel model;
};
