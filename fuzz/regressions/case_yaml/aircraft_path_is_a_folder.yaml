units: in-lbf-s
aircraft: ../d270a   # a folder, not a file
