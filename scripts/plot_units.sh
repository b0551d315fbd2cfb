# Axis labels from column and parameter names (sourced by the plot scripts):
# the unit suffix the names carry (SPEC "Units": SI unless the name says
# otherwise) becomes a bracketed unit, e.g. p_body_kpa -> "p_body [kPa]",
# robot.controller.k_p_v_per_radps -> "robot.controller.k_p [V/(rad/s)]".
unit_label() {
  local name=$1 suffix unit
  for pair in _v_per_radps:'V/(rad/s)' _kpa:kPa _pa:Pa _mps2:'m/s^2' _mps:'m/s' _radps:'rad/s' _rad:rad \
              _deg:deg _cm:cm _mm:mm _m:m _ms:ms _s:s _kg:kg _g:g _n:N _hz:Hz _v:V; do
    suffix=${pair%%:*}; unit=${pair#*:}
    if [ "${name%"$suffix"}" != "$name" ]; then echo "${name%"$suffix"} [$unit]"; return; fi
  done
  echo "$name"
}
