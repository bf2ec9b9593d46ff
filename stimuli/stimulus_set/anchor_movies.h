#pragma once
// MUSHRA anchors (ITU-R BS.1534's low-quality anchor, taken over for video): a copy of a
// clip degraded in a known way, hidden among the clips a MUSHRA trial rates, so that a
// participant's scale has a floor every one of them shares. Each is an H.264 MP4
// (yuv420p, faststart) of the source's size, frame rate and frame count, without sound:
//   "quarter_resolution": every frame scaled to a quarter of its width and height
//     (swscale, bicubic), then back up to its size (bilinear): fine detail, as of the
//     lips and the eyes, is gone, the motion kept;
//   "frame_drop": three frames in four dropped, each frame kept (0, 4, 8, ...) held for
//     four: the motion at a quarter of its rate, the detail kept.
// What it does not do: choose the clips (runner/catch_movies does, from the protocol).

#include <filesystem>
#include <string>

namespace facestudy::stimulus_set {

// How much a quarter_resolution anchor shrinks each side, and how many frames a
// frame_drop anchor holds each kept one.
inline constexpr int kAnchorFactor = 4;

// Whether `kind` is an anchor this file makes ("quarter_resolution", "frame_drop").
bool IsAnchorKind(const std::string& kind);

// Writes `target` (atomically, its folder made): the anchor of kind `kind` of `source`.
// Throws InputError(source, 0, ...) for a source that cannot be decoded, has no frame,
// is smaller than 16 x 16 pixels or runs at a frame rate that is not a whole number of
// frames per second; std::invalid_argument for an unknown kind.
void WriteAnchor(const std::filesystem::path& source, const std::filesystem::path& target,
                 const std::string& kind);

}  // namespace facestudy::stimulus_set
