#pragma once
// The deck as text, before Teuchos converts it: the checks that Teuchos' XML reader does not
// make. Teuchos reads a number by its prefix ("3,0e10" is 3, "0x10" as an int is 0), turns
// "nan" into a number, keeps the last of two parameters of one name, and recurses once per
// nested list; fracsim reads the raw attribute strings itself, so that every number is read
// whole or refused with the full parameter path.

#include <cstddef>
#include <string>

namespace Teuchos {
class XMLObject;
}

namespace fracsim {

/// The largest deck fracsim reads [bytes]: a deck is a few kilobytes; a bigger input is a
/// mistake (--xml=/dev/zero, a results file).
inline constexpr std::size_t kMaxDeckBytes = std::size_t{64} << 20;
/// The deepest nesting of XML elements in a deck (fracsim's own lists go 4 deep, NOX's 6).
inline constexpr int kMaxDeckDepth = 64;

/// Reads the whole file at `path` (a regular file, a pipe, a FIFO) into a string, refusing
/// more than `maxBytes`, and gives up when SIGINT or SIGTERM asks for a stop while it waits
/// (throws Interrupted). InputError naming `what` and the path when it cannot be read.
std::string readInputFile(const std::string& path, const std::string& what,
                          std::size_t maxBytes = kMaxDeckBytes);

/// `text` without a leading UTF-8 byte-order mark.
std::string withoutByteOrderMark(const std::string& text);

/// Throws InputError naming `name` when `xml` nests elements deeper than kMaxDeckDepth or is
/// longer than kMaxDeckBytes; a linear scan, made before any recursive parser sees the text.
void checkDeckShape(const std::string& xml, const std::string& name);

/// A double written whole in decimal ("3.0e10", "-2", ".5"), finite and normal (zero or of
/// magnitude at least 2.2e-308: fracsim flushes subnormals to zero); InputError("`where`: ...")
/// otherwise.
double parseDeckDouble(const std::string& raw, const std::string& where);

/// An integer written whole in decimal within [lo, hi]; InputError("`where`: ...") otherwise.
long long parseDeckInteger(const std::string& raw, const std::string& where, long long lo,
                           long long hi);

/// Checks the raw strings of a deck's XML tree before Teuchos converts them: every number of a
/// double, int or long long parameter and of their arrays reads whole (parseDeckDouble,
/// parseDeckInteger), and no name appears twice in one list. `path` names `list`
/// ("fracsim"); errors name the full parameter path.
void checkDeckValues(const Teuchos::XMLObject& list, const std::string& path);

} // namespace fracsim
