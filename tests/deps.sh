# Debian 12 packages the build, the tests and the pipelines need; sourced by tests/run.sh and
# pipelines/*.sh. `ensure_packages` installs the missing ones with apt-get (as root, or via sudo).
WHYCOMB_PACKAGES=(
  meson ninja-build pkg-config g++ libgtest-dev
  libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  gstreamer1.0-tools gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  gstreamer1.0-plugins-bad gstreamer1.0-plugins-ugly gstreamer1.0-libav
  libaravis-dev libusb-1.0-0-dev aravis-tools-cli
  python3-gi python3-gst-1.0 gir1.2-gstreamer-1.0 gir1.2-gst-plugins-base-1.0
  librsvg2-bin
)

ensure_packages() {
  local missing=()
  for p in "${WHYCOMB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing missing packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Configures (once) and builds the project in $1 (default: build).
build_project() {
  local dir="${1:-build}"
  if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" --buildtype=release
  fi
  ninja -C "$dir" -j "$(nproc)"
}
