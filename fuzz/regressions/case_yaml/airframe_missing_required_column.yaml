# Found by fuzz_case_yaml: a wing table without its required stiffness columns escaped as std::out_of_range
# (map::at) from io/airframe_input.cpp; a missing required column now reads as zeros after its error.
units: SI
airframe:
  wing:
    length: 1
    sections: {columns: [span, weight_per_length], rows: [[0, 1], [1, 1]]}
