#ifndef PLATEBIF_CONTINUATION_BRANCH_FILE_NAME_H_
#define PLATEBIF_CONTINUATION_BRANCH_FILE_NAME_H_

#include <string>

namespace platebif {

// The one definition of a branch label's characters and of its CSV's name,
// used by the writer (continuation/diagram_writer.cc) and by every reader
// (output/diagram_files.cc; python/platebif/_results.py is tested against it):
//   branch label  1 to kMaxBranchLabelLength of A-Z a-z 0-9 and
//                 kBranchLabelPunctuation                  "primary", "bif1+", "bif1+.2-"
//   branch file   branch_<id>_<label, not starting with . + ->.csv
// Letters, digits and + - . are safe in a file name and in a gnuplot string,
// and a name that cannot start with one of . + - cannot be read as an option
// or a hidden file.
inline constexpr char kBranchLabelPunctuation[] = "_.+-";
inline constexpr int kMaxBranchLabelLength = 64;

bool IsBranchLabelCharacter(char c);
// The label set in words, for messages: "1 to 64 of A-Z a-z 0-9 _ . + -".
std::string BranchLabelGrammar();
bool IsBranchLabel(const std::string& text);

// "branch_<id>_<label>.csv" with every character outside the label set (and
// a leading . + -) written '_', so the name always passes IsBranchFileName
// for labels of at most kMaxBranchLabelLength characters.
std::string BranchFileName(int id, const std::string& label);
bool IsBranchFileName(const std::string& text);

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_BRANCH_FILE_NAME_H_
