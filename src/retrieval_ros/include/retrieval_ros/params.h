// Reading a node's private parameters with the checks DESIGN.md §7 asks for: a nonsense value stops
// the node at start with the parameter named. Each reader takes the default when the parameter is
// not set and throws std::invalid_argument("~name must be ... (got value)") when the value is out of
// range; the node's constructor lets it through to main, which logs it and exits.
#pragma once

#include <ros/node_handle.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace retrieval_ros {

namespace detail {

template <class T>
std::string text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

template <class T>
T read(const ros::NodeHandle& pnh, const std::string& name, T fallback) {
  T value = fallback;
  pnh.param(name, value, fallback);
  return value;
}

[[noreturn]] inline void refuse(const std::string& name, const std::string& rule, const std::string& got) {
  throw std::invalid_argument("~" + name + " must be " + rule + " (got " + got + ")");
}

}  // namespace detail

template <class T>
T positiveParam(const ros::NodeHandle& pnh, const std::string& name, T fallback) {
  const T value = detail::read(pnh, name, fallback);
  if (!(value > 0)) detail::refuse(name, "> 0", detail::text(value));
  return value;
}

template <class T>
T paramAtLeast(const ros::NodeHandle& pnh, const std::string& name, T fallback, T min) {
  const T value = detail::read(pnh, name, fallback);
  if (!(value >= min)) detail::refuse(name, ">= " + detail::text(min), detail::text(value));
  return value;
}

// Within [lo, hi].
template <class T>
T paramInRange(const ros::NodeHandle& pnh, const std::string& name, T fallback, T lo, T hi) {
  const T value = detail::read(pnh, name, fallback);
  if (!(value >= lo && value <= hi))
    detail::refuse(name, "in [" + detail::text(lo) + ", " + detail::text(hi) + "]", detail::text(value));
  return value;
}

// A string that must not be empty.
inline std::string nonEmptyParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& fallback) {
  const std::string value = detail::read(pnh, name, fallback);
  if (value.empty()) detail::refuse(name, "a non-empty string", "''");
  return value;
}

}  // namespace retrieval_ros
