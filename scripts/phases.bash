# Phase headers for scripts/start.sh and scripts/test.sh (sourced): `phase NAME` prints
#   == [ 1:23 ] native build ==
# with the time since the script started, so a newcomer sees where the minutes go.
PHASES_STARTED=$SECONDS

elapsed_total() {
  local s=$((SECONDS - PHASES_STARTED))
  printf '%d:%02d' $((s / 60)) $((s % 60))
}

phase() {
  printf '\n== [ %s ] %s ==\n' "$(elapsed_total)" "$*"
}
