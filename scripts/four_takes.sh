# The small end-to-end set that scripts/sanitize.sh and scripts/stress.sh share, sourced by
# both: four takes of the built-in actors, and a protocol over them.
#   four_takes ACTORS_DIR OUT_DIR             copies the four takes to OUT_DIR
#   four_take_protocol FILE NAME BLOCKS SEED  writes the protocol (blocks even)
four_takes() {
  mkdir -p "$2"
  for t in happy sad agreement_yes disgust; do cp "$1/mocap/takes/$t.c3d" "$2/"; done
}

four_take_protocol() {
  cat >"$1" <<TOML
[study]
name = "$2"
blocks = $3
seed = $4

[pairs]
expressions = ["happy", "sad", "agreement_yes", "disgust"]

[display]
refresh_hz = 60
movie_fps = 30
TOML
}
