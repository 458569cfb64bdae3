//! The `rovray` command's option handling, shared with the conformance
//! harness: POV-Ray's switches, INI files, and how they become settings.

pub mod options;
pub mod resume;
pub mod settings;
