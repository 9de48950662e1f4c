//! The MAC runtime library and running compiled MAC programs on the emulator (in progress).
