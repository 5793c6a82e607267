#pragma once
// What the commands that name styles share (pair_style, fix, region, dump, compute).
#include <fmt/format.h>

#include "app/registry.h"
#include "app/session.h"
#include "shell/args.h"

namespace sph::commands {

// The style of `kind` named by word i; an unknown name is "<command>: unknown <kind> 'x'"
// with the nearest name suggested.
inline const Entry& findStyle(const Session& session, const Args& args, EntryKind kind, size_t i) {
  const Registry& registry = session.registry();
  const Entry* style = registry.find(kind, args[i]);
  if (!style) {
    args.failWith(i, fmt::format("unknown {} '{}'{}", entryKindName(kind), args[i],
                                 registry.suggestion(kind, args[i])));
  }
  return *style;
}

// Runs the style named by word i with messages prefixed "<command> <style>".
inline void runStyle(Session& session, const Args& args, const Entry& style, size_t i) {
  style.run(session, args.withContext(args.command() + " " + args[i]));
}

}  // namespace sph::commands
