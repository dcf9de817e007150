// What a message tells its reader to do next. Core names the remedy; the
// program that shows the message says how to reach it: the command line
// names a command ("asmplan parts PRODUCT"), a library's caller has its own
// means. Until the program gives its wording, messages leave the remedy out.
#pragma once

#include <string>

namespace asmplan {

enum class Remedy {
  ListParts,     // every part of the product, by name
  ExplainSplit,  // what blocks a given split
  ListBlocking,  // every pair of parts that blocks another
  ImportMeshes,  // make a product of meshes; the subject is the file or folder
};

// How a reader reaches the remedy, as a noun phrase the message puts in a
// sentence ("... more; " + means + " lists them"), or "" for none.
using RemedyWording = std::string (*)(Remedy remedy, const std::string& subject);

// Sets the wording for the whole process (nullptr: none). Call it at start,
// before the threads that may compose messages.
void setRemedyWording(RemedyWording wording);

// The wording of the remedy for the subject, "" when none is set.
std::string remedyMeans(Remedy remedy, const std::string& subject = "");

// before + the means + after, or "" when the remedy has no wording.
std::string remedyClause(Remedy remedy, const std::string& before, const std::string& after,
                         const std::string& subject = "");

}  // namespace asmplan
