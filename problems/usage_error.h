#ifndef PLATEBIF_PROBLEMS_USAGE_ERROR_H_
#define PLATEBIF_PROBLEMS_USAGE_ERROR_H_

#include <stdexcept>

namespace platebif {

// Bad user input (STYLE.md, error tier 2): a scene file or command-line option
// that is unknown, malformed or out of range. what() is one complete sentence
// naming the option (and the scene file, when it came from one), the value and
// what is allowed, e.g. "plate.nu = 0.7: must satisfy -1 < nu < 0.5". Every
// command reports it on stderr and exits with code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_USAGE_ERROR_H_
