// A trace decision as a picture (`sdg render --decision`): the stage it was
// taken in, its candidate and witness highlighted, its `sdg explain` sentence
// as the story; for a Step 7 decision the mesh as it was when the edge pair
// was taken from the queue.
#pragma once

#include "cli/svg_picture.hpp"
#include "cli/trace_events.hpp"

#include <string>
#include <vector>

namespace sdg::cli {

// A decision by its trace line ("1234"), or the decision on an element: an
// edge "I,J" (its refusal or deletion, else its addition) or a face "I,J,K"
// (a refusing edge pair, else the inserting one). Throws std::invalid_argument
// when there is none.
const TraceEvent& find_decision(const std::vector<TraceEvent>& events, const std::string& spec);

// Sets the stage, the faces shown, the highlights and the story of `request`.
void show_decision(const std::vector<TraceEvent>& events, const TraceEvent& decision, PictureRequest& request);

// "12" (a point), "12,40" or "12-40" (an edge), "1,2,3" (a face); throws std::invalid_argument.
std::vector<std::size_t> parse_element(const std::string& text);

}  // namespace sdg::cli
