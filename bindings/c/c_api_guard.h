// The boundary of the C API: every entry point runs its body through guarded(), which
// turns loci's typed exceptions into status codes and keeps the message for
// loci_last_error() (thread-local).
#pragma once

#include <exception>
#include <string>

#include "bindings/c/loci.h"
#include "engine/base/error.h"

namespace loci::capi {

inline std::string& lastError() {
  thread_local std::string message;
  return message;
}

template <class F>
loci_status guarded(F&& body) {
  auto fail = [](const std::exception& e, loci_status s) {
    lastError() = e.what();
    return s;
  };
  try {
    body();
    lastError().clear();
    return LOCI_OK;
  } catch (const InconsistentEvidence& e) {
    return fail(e, LOCI_ERR_INCONSISTENT_EVIDENCE);
  } catch (const ModelTooLarge& e) {
    return fail(e, LOCI_ERR_MODEL_TOO_LARGE);
  } catch (const FormatError& e) {
    return fail(e, LOCI_ERR_FORMAT);
  } catch (const DataError& e) {
    return fail(e, LOCI_ERR_DATA);
  } catch (const InvalidArgument& e) {
    return fail(e, LOCI_ERR_INVALID_ARGUMENT);
  } catch (const std::exception& e) {
    return fail(e, LOCI_ERR_OTHER);
  }
}

inline void requireNonNull(const void* p, const char* what) {
  if (!p) throw InvalidArgument(std::string(what) + " is NULL");
}

}  // namespace loci::capi
