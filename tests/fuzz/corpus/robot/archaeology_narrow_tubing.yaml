# Fuzz seed: the archaeology preset with its deployed supply tubing.
kind: robot
preset: archaeology
base_station: {variant: narrow_tubing}
tip_cap: {present: true}
