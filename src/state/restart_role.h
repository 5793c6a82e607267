#pragma once

namespace sph {

// What a command leaves in the state, as restart files see it.
enum class RestartRole {
  Replayed,  // configures styles, fixes, outputs, settings: recorded and replayed on read
  Scene,     // creates the box and particles (create_box, read_data): the file's scene
             // (box, types, masses, groups, particles) is loaded where it stood
  InScene,   // changes only what the scene snapshot holds (particles, groups, masses)
  Stateless  // leaves nothing a restart needs (output, flow control, run, variables*)
};
// * variables, step, time and the time step are written to restart files directly.

}  // namespace sph
