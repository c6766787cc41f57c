units: in-lbf-s
aircraft: !ircraft.yaml
