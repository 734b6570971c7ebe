#include "sdg/core/params.hpp"

namespace sdg {

const std::vector<ParamDescriptor>& param_descriptors() {
  static const std::vector<ParamDescriptor> table = {
      {"leaf_srch_len_factmax", "factor", "calibrated", "Step 2", 0, 1000, true, &Params::leaf_srch_len_factmax},
      {"leaf_search_cone_angle", "deg", "paper", "Step 2", 0, 180, true, &Params::leaf_search_cone_angle},
      {"edge_overlay_anglemin", "deg", "paper", "Rule 1", 0, 90, false, &Params::edge_overlay_anglemin},
      {"thin_triangle_anglemin", "deg", "paper", "Rule 2", 0, 90, false, &Params::thin_triangle_anglemin},
      {"ring_classifier_anglemin", "deg", "paper", "Definition 1", 0, 180, false, &Params::ring_classifier_anglemin},
      {"ring_classifier_percentagemax", "percent", "calibrated", "Definition 1", 0, 100, false,
       &Params::ring_classifier_percentagemax},
      {"path_classifier_anglemin", "deg", "paper", "Definition 2", 0, 180, false, &Params::path_classifier_anglemin},
      {"clustering_factormax", "factor", "calibrated", "Rule 3", 0, 1000, true, &Params::clustering_factormax},
      {"almost_perpendicular_classifier_anglemin", "deg", "paper", "Definition 3", 0, 90, false,
       &Params::almost_perpendicular_classifier_anglemin},
      {"path_conn_factormax", "factor", "calibrated", "Rule 5", 0, 1000, true, &Params::path_conn_factormax},
      {"almost_parallel_classifier_anglemax", "deg", "paper", "Definition 4", 0, 90, false,
       &Params::almost_parallel_classifier_anglemax},
      {"quadri_edge_anglemin", "deg", "calibrated", "Rule 6", 0, 180, false, &Params::quadri_edge_anglemin},
      {"search_space_anglemin", "deg", "paper", "Rule 7", 0, 90, false, &Params::search_space_anglemin},
      {"overlay_anglemin", "deg", "paper", "Rule 11", 0, 90, false, &Params::overlay_anglemin},
      {"facepair_anglemin", "deg", "paper", "Rule 12", 0, 180, false, &Params::facepair_anglemin},
      {"edgepair_anglemax", "deg", "paper", "Rule 13", 0, 180, false, &Params::edgepair_anglemax},
  };
  return table;
}

}  // namespace sdg
