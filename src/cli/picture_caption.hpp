// The words of the pictures and the viewer: a stage's title, its caption
// naming the rules the step ran (from the registry's order, with those the
// run disabled named as off), the paper's description of the step for
// slides, and the notes that state how a result was made: the rule set, the
// reading set and every parameter that differs from its default.
#pragma once

#include "sdg/core/params.hpp"

#include <string>
#include <vector>

namespace sdg::cli {

// "SDG(3)" .. ; "point set P", "reconstruction".
std::string stage_title(int stage);

// "Step 7: triangle filling (Rules 1, 2, 9–12, 14; Definition 5; Rule 13 off)". `disabled`:
// registry names ("rule13", "def1"); stage 0 is the point set, 7 the mesh.
std::string stage_caption(int stage, const std::vector<std::string>& disabled = {});

// Two or three sentences of what the step does, after the paper (slides).
std::vector<std::string> stage_story(int stage);

// The registry names in a rule_set note ("without rule13, def1; with max_len"
// gives rule13, def1); none for the full set.
std::vector<std::string> disabled_in_rule_set_note(const std::string& note);

// "edgepair_anglemax = 180 (default 120)" for every parameter that differs
// from its default.
std::vector<std::string> changed_params(const Params& params);

// Text for an SVG text node.
std::string xml_escape(const std::string& text);

// Lines of at most about `width` characters, broken at spaces.
std::vector<std::string> wrap_words(const std::string& text, std::size_t width);

}  // namespace sdg::cli
