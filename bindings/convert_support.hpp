#pragma once
// Conversions from Python values shared by every binding. A value of the wrong type is a
// TypeError naming the field ("PurePursuitConfig.along_track_gain must be a number, got 'x'
// (str)"); a value of the right type the field cannot hold (an integer too large for a float or
// for the field, a negative count, an index past the end) is a ValueError naming the field and
// its valid range. Nothing here decides what a value means: the core validates that.
#include <nanobind/nanobind.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include "tread/error.hpp"

namespace tread::bindings {

/** repr(value), cut to 80 characters so a megabyte string is not echoed back. */
inline std::string short_repr(nanobind::handle value) {
  PyObject* text = PyObject_Repr(value.ptr());
  std::string out = "<unprintable>";
  if (text != nullptr) {
    Py_ssize_t size = 0;
    const char* data = PyUnicode_AsUTF8AndSize(text, &size);
    if (data != nullptr) out.assign(data, static_cast<std::size_t>(size));
    Py_DECREF(text);
  }
  PyErr_Clear();
  if (out.size() > 80) out = out.substr(0, 77) + "...";
  return out;
}

/** Throws TypeError: "<field> must be <expected>, got <repr> (<type>)". */
[[noreturn]] inline void throw_type(std::string_view field, std::string_view expected, nanobind::handle value) {
  const std::string message = std::string(field) + " must be " + std::string(expected) + ", got " +
                              short_repr(value) + " (" + Py_TYPE(value.ptr())->tp_name + ")";
  throw nanobind::type_error(message.c_str());
}

/** A float from any real number (int, float, numpy scalar); TypeError for anything else. */
inline double to_double(nanobind::handle value, std::string_view field) {
  PyObject* o = value.ptr();
  if (PyFloat_CheckExact(o)) return PyFloat_AS_DOUBLE(o);
  if (o == Py_None || PyUnicode_Check(o) || PyBytes_Check(o) || PyBool_Check(o)) {
    throw_type(field, "a number", value);
  }
  const double x = PyFloat_AsDouble(o);
  if (x == -1.0 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) {
      throw_invalid_message(std::string(field) + " must be finite, got an integer too large for a float (" +
                            short_repr(value) + ")");
    }
    throw_type(field, "a number", value);
  }
  return x;
}

/** A Python bool (True/False only: 0 and 1 are refused so a misplaced number is noticed). */
inline bool to_bool(nanobind::handle value, std::string_view field) {
  if (!PyBool_Check(value.ptr())) throw_type(field, "True or False", value);
  return value.ptr() == Py_True;
}

/**
 * The value of an integer (int, numpy integer; not bool, not float) as a long long; TypeError
 * naming field for anything else. overflow is set when it does not fit.
 */
inline long long integer_value(nanobind::handle value, std::string_view field, bool& overflow) {
  PyObject* o = value.ptr();
  if (PyBool_Check(o) || !PyIndex_Check(o)) throw_type(field, "an integer", value);
  PyObject* index = PyNumber_Index(o);
  if (index == nullptr) {
    PyErr_Clear();
    throw_type(field, "an integer", value);
  }
  int too_large = 0;
  const long long x = PyLong_AsLongLongAndOverflow(index, &too_large);
  Py_DECREF(index);
  PyErr_Clear();
  overflow = too_large != 0;
  return x;
}

/** An integer (int, numpy integer; not bool, not float) in [lo, hi]; ValueError outside. */
inline long long to_integer(nanobind::handle value, std::string_view field, long long lo, long long hi) {
  bool overflow = false;
  const long long x = integer_value(value, field, overflow);
  if (overflow || x < lo || x > hi) {
    throw_invalid_message(std::string(field) + " must be an integer in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + short_repr(value));
  }
  return x;
}

/** An unsigned count of type T in [lo, hi] (hi at most T's maximum). */
template <class T>
T to_count(nanobind::handle value, std::string_view field, T lo = 0,
           T hi = static_cast<T>(std::min<unsigned long long>(std::numeric_limits<T>::max(),
                                                               std::numeric_limits<long long>::max()))) {
  return static_cast<T>(to_integer(value, field, static_cast<long long>(lo), static_cast<long long>(hi)));
}

/**
 * An index into `count` elements (segments, waypoints, samples): an integer in [0, count - 1].
 * @throws ValueError "segment must be in [0, 2], got 3" (or "... has no elements" when count is 0).
 */
inline std::size_t to_index(nanobind::handle value, std::string_view field, std::size_t count) {
  bool overflow = false;
  const long long x = integer_value(value, field, overflow);
  if (count == 0) throw_invalid_message(std::string(field) + ": there are no elements to index");
  const long long last = static_cast<long long>(count - 1);
  if (overflow || x < 0 || x > last) {
    throw_invalid_message(std::string(field) + " must be in [0, " + std::to_string(last) + "], got " +
                          short_repr(value));
  }
  return static_cast<std::size_t>(x);
}

/** A bound C++ object of class T (by reference); TypeError naming `expected` otherwise. */
template <class T>
T& to_object(nanobind::handle value, std::string_view field, std::string_view expected) {
  if (!nanobind::isinstance<T>(value)) throw_type(field, expected, value);
  return nanobind::cast<T&>(value);
}

/** A dict (TypeError naming the field otherwise). */
inline nanobind::dict to_dict(nanobind::handle value, std::string_view field) {
  if (!nanobind::isinstance<nanobind::dict>(value)) throw_type(field, "a dict", value);
  return nanobind::borrow<nanobind::dict>(value);
}

/** A dict key that must be a str (the name of a field). */
inline std::string key_name(nanobind::handle key, std::string_view field) {
  if (!PyUnicode_Check(key.ptr())) throw_type(std::string(field) + " keys", "field names (str)", key);
  Py_ssize_t size = 0;
  const char* data = PyUnicode_AsUTF8AndSize(key.ptr(), &size);
  if (data == nullptr) {
    PyErr_Clear();
    throw_type(std::string(field) + " keys", "UTF-8 field names", key);
  }
  return std::string(data, static_cast<std::size_t>(size));
}

/** True for a list, tuple or other sequence that is not a str or bytes. */
inline bool is_sequence(nanobind::handle value) {
  return PySequence_Check(value.ptr()) && !PyUnicode_Check(value.ptr()) && !PyBytes_Check(value.ptr());
}

}  // namespace tread::bindings
