#pragma once
// A program that a batch starts as its child (`twoscale run`, `jointgen`) stops when that batch
// dies, however it dies: a batch killed with SIGKILL cannot stop its children itself, so the
// kernel is asked to send them SIGTERM instead (Linux's PR_SET_PDEATHSIG).
//
// Ownership: nothing is held; stop_with_parent() changes only the calling process's settings.

namespace process {

/// The variable a parent sets in its child's environment to its own pid (batch::ChildProcess).
inline constexpr const char* kParentPidVariable = "TWOSCALE_PARENT_PID";

/// When kParentPidVariable names this process's parent: SIGTERM to this process when the parent
/// dies, and at once when it has died already. Without the variable: nothing. Call it after the
/// process has set up how it takes SIGTERM (an InterruptWatch), before its long work.
void stop_with_parent();

}  // namespace process
