// How the command line prints a model and a set of contacts for a person to read: shared by
// info, evaluate, check and search.
#pragma once

#include <holdfast/contact.h>
#include <holdfast/model.h>
#include <holdfast/quality.h>

#include <ostream>
#include <string>
#include <vector>

namespace holdfast::cli {

// "lshape.xy (2D, 6 segments, refined 2 times)".
std::string describe_model(const Model& model, int refine);
// The contacts' poses, in six significant digits (what a person reads; JSON and --contacts-out
// carry every digit).
void print_contacts(std::ostream& out, const std::vector<Contact>& contacts, int dimension);
// Force closure and the measures; `hint` follows a set that is not force closure.
void print_quality(std::ostream& out, const Quality& quality, const std::string& hint = "");
// The task wrenches a result's task factor refers to, numbered as task_wrench counts them;
// nothing without a task.
void print_task(std::ostream& out, const ContactSettings& settings, int dimension);

}  // namespace holdfast::cli
