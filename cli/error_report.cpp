#include "cli/error_report.h"

#include <nlohmann/json.hpp>

#include <ostream>

#include "dsl/parser/diagnostic.h"
#include "engine/base/error.h"
#include "engine/io/positioned_format_error.h"
#include "kb/yaml/knowledge_error.h"

namespace loci::cli {
namespace {

constexpr int kInputError = 1, kUsageError = 2, kInternalError = 3;

// `what` without a leading "prefix: ", for messages whose position has its own fields.
std::string without(const std::string& what, const std::string& prefix) {
  return what.rfind(prefix + ": ", 0) == 0 ? what.substr(prefix.size() + 2) : what;
}

}  // namespace

ErrorReport ErrorReport::usage(std::string message, std::string help) {
  ErrorReport r;
  r.kind_ = "usage";
  r.exitCode_ = kUsageError;
  r.text_ = "loci: error: " + message + "\n(see '" + help + "')";
  r.message_ = std::move(message);
  return r;
}

ErrorReport ErrorReport::of(const std::exception_ptr& e) {
  ErrorReport r;
  try {
    std::rethrow_exception(e);
  } catch (const Error& x) {
    r.exitCode_ = kInputError;
    r.text_ = std::string("loci: error: ") + x.what();
    r.message_ = x.what();
    r.classify(x);
  } catch (const std::exception& x) {
    r.message_ = x.what();
  } catch (...) {
    r.message_ = "an exception of unknown type";
  }
  if (r.kind_.empty()) {
    r.kind_ = "internal";
    r.exitCode_ = kInternalError;
    r.text_ = "loci: internal error: " + r.message_;
  }
  return r;
}

void ErrorReport::classify(const Error& x) {
  kind_ = "data";  // any loci::Error not named below: input the command could not use
  if (const auto* m = dynamic_cast<const dsl::ModelError*>(&x)) {
    kind_ = "model";
    message_ = m->message();
    text_ = m->what();  // already "file:line:column: error: ..." with the line quoted
    file_ = m->file();
    line_ = m->line();
    column_ = m->column();
  } else if (const auto* f = dynamic_cast<const FormatError*>(&x)) {
    kind_ = "format";
    file_ = f->file();
    line_ = f->line();
    std::string where = f->file() + ":" + std::to_string(f->line());
    if (const auto* p = dynamic_cast<const PositionedFormatError*>(f)) {
      column_ = p->column();
      where += ":" + std::to_string(p->column());
    }
    message_ = without(message_, where);
    if (const auto* k = dynamic_cast<const KnowledgeError*>(f)) {
      path_ = k->yamlPath();
      message_ = without(message_, k->yamlPath().empty() ? "(top)" : k->yamlPath());
    }
  } else if (const auto* d = dynamic_cast<const DataError*>(&x)) {
    message_ = d->detail();
    path_ = d->path();
    file_ = d->file();
  } else if (dynamic_cast<const InconsistentEvidence*>(&x)) {
    kind_ = "inconsistent_evidence";
  } else if (dynamic_cast<const ModelTooLarge*>(&x)) {
    kind_ = "model";
  }
}

void ErrorReport::print(std::ostream& os, bool json) const {
  if (!json) {
    os << text_ << "\n";
    return;
  }
  nlohmann::ordered_json j;
  j["kind"] = kind_;
  j["message"] = message_;
  if (!file_.empty()) j["file"] = file_;
  if (line_ > 0) j["line"] = line_;
  if (column_ > 0) j["column"] = column_;
  if (!path_.empty()) j["path"] = path_;
  nlohmann::ordered_json out;
  out["error"] = j;
  os << out.dump() << "\n";
}

bool ErrorReport::jsonRequested(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") return false;
    if (a == "--json" || a.rfind("--json=", 0) == 0) return true;
  }
  return false;
}

}  // namespace loci::cli
