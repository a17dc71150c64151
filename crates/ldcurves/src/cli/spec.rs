//! Space specifications.
