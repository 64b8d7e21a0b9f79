#include "fracsim/model/deck_text.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/stop_signals.hpp"

#include <Teuchos_XMLObject.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <set>
#include <vector>

namespace fracsim {

namespace {

const std::string kByteOrderMark = "\xEF\xBB\xBF";

/// Closes a file descriptor when it goes out of scope.
class FileDescriptor {
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0)
      ::close(fd_);
  }
  int get() const { return fd_; }

private:
  int fd_;
};

std::string megabytes(std::size_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

/// Throws Interrupted when SIGINT or SIGTERM asked this process to stop.
void stopIfAsked(const std::string& what, const std::string& path) {
  if (const int signal = requestedStopSignal(); signal != 0)
    throw Interrupted(std::string("stopped by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                          " while reading " + what + " '" + path + "'",
                      signal);
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

/// Whether a double's bits are those of a subnormal number. Read from the bits: with
/// denormals-are-zero on (flushSubnormalsToZero) a comparison would see 0.
bool isSubnormal(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  const std::uint64_t exponent = (bits >> 52) & 0x7FFU;
  const std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  return exponent == 0 && mantissa != 0;
}

bool isZeroBits(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits << 1) == 0;
}

std::string quoted(const std::string& text) {
  return "\"" + text + "\"";
}

/// The entries of an array string "{a, b, c}"; InputError naming `where` when it has no braces.
std::vector<std::string> arrayEntries(const std::string& value, const std::string& where) {
  const std::string text = trim(value);
  if (text.size() < 2 || text.front() != '{' || text.back() != '}')
    throw InputError(where + ": " + quoted(value) +
                     " is not an array: write its entries in braces, e.g. {1.0, 2.0}");
  const std::string inner = trim(text.substr(1, text.size() - 2));
  std::vector<std::string> entries;
  if (inner.empty())
    return entries;
  std::size_t start = 0;
  while (true) {
    const auto comma = inner.find(',', start);
    entries.push_back(trim(inner.substr(start, comma - start)));
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  return entries;
}

enum class NumberKind { Double, Int, LongLong, None };

NumberKind kindOf(const std::string& type) {
  if (type == "double" || type == "float")
    return NumberKind::Double;
  if (type == "int")
    return NumberKind::Int;
  if (type == "long long")
    return NumberKind::LongLong;
  return NumberKind::None;
}

void checkNumber(NumberKind kind, const std::string& text, const std::string& where) {
  switch (kind) {
  case NumberKind::Double:
    parseDeckDouble(text, where);
    break;
  case NumberKind::Int:
    parseDeckInteger(text, where, INT_MIN, INT_MAX);
    break;
  case NumberKind::LongLong:
    parseDeckInteger(text, where, LLONG_MIN, LLONG_MAX);
    break;
  case NumberKind::None:
    break;
  }
}

/// Checks the value string of one parameter of the given Teuchos type.
void checkValue(const std::string& type, const std::string& value, const std::string& where) {
  if (type == "bool") {
    // Teuchos' spellings (XMLObject::getRequiredBool), in any case.
    std::string word;
    for (const char c : trim(value))
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* spelling : {"true", "false", "yes", "no", "1", "0"})
      if (word == spelling)
        return;
    throw InputError(where + ": " + quoted(value) + " is not a bool: write true or false");
  }
  const std::string arrayPrefix = "Array(";
  if (type.compare(0, arrayPrefix.size(), arrayPrefix) == 0 && type.back() == ')') {
    const NumberKind kind = kindOf(type.substr(arrayPrefix.size(), type.size() - 7));
    if (kind == NumberKind::None)
      return;
    const auto entries = arrayEntries(value, where);
    for (std::size_t k = 0; k < entries.size(); ++k)
      checkNumber(kind, entries[k], where + ", entry " + std::to_string(k));
    return;
  }
  checkNumber(kindOf(type), value, where);
}

} // namespace

std::string readInputFile(const std::string& path, const std::string& what, std::size_t maxBytes) {
  const std::string name = what + " '" + path + "'";
  // Non-blocking, so that a FIFO without a writer does not hold the open (and the signals) up.
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (file.get() < 0)
    throw InputError("cannot read " + name + ": " + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.get(), &info) != 0)
    throw InputError("cannot read " + name + ": " + std::strerror(errno));
  if (S_ISDIR(info.st_mode))
    throw InputError("cannot read " + name + ": it is a directory");
  const auto tooBig = [&] {
    return InputError(name + " is larger than " + megabytes(maxBytes) + ", the most fracsim " +
                      "reads (a deck is a few kilobytes): is it the right file?");
  };
  if (S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > maxBytes)
    throw tooBig();
  std::string text;
  std::vector<char> buffer(std::size_t{1} << 16);
  while (true) {
    pollfd waiting{file.get(), POLLIN, 0};
    const int ready = ::poll(&waiting, 1, 200); // ms: how soon a stop signal is seen
    // Only a wait ends at a stop signal: a file at hand is read whole, and the time loop
    // answers a stop asked for meanwhile after its first step.
    if (ready == 0 || (ready < 0 && errno == EINTR)) {
      stopIfAsked(what, path);
      continue;
    }
    if (ready < 0)
      throw InputError("cannot read " + name + ": " + std::strerror(errno));
    const ssize_t got = ::read(file.get(), buffer.data(), buffer.size());
    if (got == 0)
      break;
    if (got < 0) {
      if (errno == EAGAIN || errno == EINTR)
        continue;
      throw InputError("cannot read " + name + ": " + std::strerror(errno));
    }
    if (text.size() + static_cast<std::size_t>(got) > maxBytes)
      throw tooBig();
    text.append(buffer.data(), static_cast<std::size_t>(got));
  }
  return text;
}

std::string withoutByteOrderMark(const std::string& text) {
  return text.compare(0, kByteOrderMark.size(), kByteOrderMark) == 0
             ? text.substr(kByteOrderMark.size())
             : text;
}

void checkDeckShape(const std::string& xml, const std::string& name) {
  if (xml.size() > kMaxDeckBytes)
    throw InputError("the deck '" + name + "' is larger than " + megabytes(kMaxDeckBytes) +
                     ", the most fracsim reads");
  if (xml.size() >= 2 &&
      ((xml[0] == '\xFF' && xml[1] == '\xFE') || (xml[0] == '\xFE' && xml[1] == '\xFF')))
    throw InputError("the deck '" + name + "' is UTF-16 (it starts with a UTF-16 byte-order " +
                     "mark): save it as UTF-8");
  int depth = 0;
  std::size_t at = 0;
  const auto skipTo = [&](const char* end, std::size_t from) {
    const auto found = xml.find(end, from);
    return found == std::string::npos ? xml.size() : found + std::strlen(end);
  };
  while ((at = xml.find('<', at)) != std::string::npos) {
    if (xml.compare(at, 4, "<!--") == 0) {
      at = skipTo("-->", at + 4);
      continue;
    }
    if (xml.compare(at, 9, "<![CDATA[") == 0) {
      at = skipTo("]]>", at + 9);
      continue;
    }
    if (at + 1 < xml.size() && (xml[at + 1] == '?' || xml[at + 1] == '!')) {
      at = skipTo(">", at + 1);
      continue;
    }
    if (at + 1 < xml.size() && xml[at + 1] == '/') {
      --depth;
      at = skipTo(">", at + 1);
      continue;
    }
    // An opening tag: find its end outside quoted attribute values.
    std::size_t end = at + 1;
    char quote = 0;
    for (; end < xml.size(); ++end) {
      const char c = xml[end];
      if (quote != 0) {
        if (c == quote)
          quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    const bool selfClosing = end < xml.size() && xml[end - 1] == '/';
    if (!selfClosing && ++depth > kMaxDeckDepth)
      throw InputError("the deck '" + name + "' nests its elements more than " +
                       std::to_string(kMaxDeckDepth) + " deep (a deck needs fewer than 12)");
    at = end;
  }
}

double parseDeckDouble(const std::string& raw, const std::string& where) {
  const std::string text = trim(raw);
  std::size_t at = 0;
  if (at < text.size() && (text[at] == '+' || text[at] == '-'))
    ++at;
  std::size_t digits = 0;
  bool nonZeroDigit = false;
  for (; at < text.size() && isDigit(text[at]); ++at, ++digits)
    nonZeroDigit |= text[at] != '0';
  if (at < text.size() && text[at] == '.')
    for (++at; at < text.size() && isDigit(text[at]); ++at, ++digits)
      nonZeroDigit |= text[at] != '0';
  bool whole = digits > 0;
  if (whole && at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    ++at;
    if (at < text.size() && (text[at] == '+' || text[at] == '-'))
      ++at;
    std::size_t exponentDigits = 0;
    for (; at < text.size() && isDigit(text[at]); ++at)
      ++exponentDigits;
    whole = exponentDigits > 0;
  }
  if (!whole || at != text.size()) {
    std::string lowered;
    for (const char c : text)
      lowered += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lowered.find("nan") != std::string::npos || lowered.find("inf") != std::string::npos)
      throw InputError(where + ": " + quoted(raw) + " is not a finite number");
    throw InputError(where + ": " + quoted(raw) +
                     " is not a number written whole in decimal (e.g. 3.0e10, with a point, "
                     "not a comma)");
  }
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && (value > DBL_MAX || value < -DBL_MAX))
    throw InputError(where + ": " + quoted(raw) +
                     " is beyond the largest double, 1.8e308: not a finite number");
  if (isSubnormal(value) || (nonZeroDigit && isZeroBits(value)))
    throw InputError(where + ": " + quoted(raw) +
                     " is below 2.2e-308, the smallest normal double (fracsim flushes smaller "
                     "numbers to zero): write 0 or a larger number");
  return value;
}

long long parseDeckInteger(const std::string& raw, const std::string& where, long long lo,
                           long long hi) {
  const std::string text = trim(raw);
  std::size_t at = 0;
  if (at < text.size() && (text[at] == '+' || text[at] == '-'))
    ++at;
  const std::size_t first = at;
  while (at < text.size() && isDigit(text[at]))
    ++at;
  if (at == first || at != text.size())
    throw InputError(where + ": " + quoted(raw) +
                     " is not an integer written whole in decimal (e.g. 10)");
  errno = 0;
  const long long value = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value < lo || value > hi)
    throw InputError(where + ": " + quoted(raw) + " is out of the range of its type, [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return value;
}

void checkDeckValues(const Teuchos::XMLObject& list, const std::string& path) {
  std::set<std::string> names;
  for (int k = 0; k < list.numChildren(); ++k) {
    const Teuchos::XMLObject& child = list.getChild(k);
    const std::string& tag = child.getTag();
    if ((tag != "Parameter" && tag != "ParameterList") || !child.hasAttribute("name"))
      continue; // Teuchos' reader reports what it cannot read
    const std::string& name = child.getAttribute("name");
    const std::string where = path + "/" + name;
    if (!names.insert(name).second)
      throw InputError(where + ": given twice in " + path + "; a name may appear once in a list");
    if (tag == "ParameterList")
      checkDeckValues(child, where);
    else if (child.hasAttribute("type") && child.hasAttribute("value"))
      checkValue(child.getAttribute("type"), child.getAttribute("value"), where);
  }
}

} // namespace fracsim
