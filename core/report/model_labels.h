#pragma once
// Labels for models named by the paths they were given as: the directories every name shares say
// nothing about one model, so they are dropped ("data/furniture/chair/a.obj" and
// "data/furniture/table/b.obj" read "chair/a.obj" and "table/b.obj").
#include <string>
#include <vector>

namespace vp {

/// Each name without the leading directories ("x/" ... "/") that all names share. A label is never
/// empty and always ends with its name's file name, so distinct names keep distinct labels.
std::vector<std::string> model_labels(const std::vector<std::string>& names);

}  // namespace vp
