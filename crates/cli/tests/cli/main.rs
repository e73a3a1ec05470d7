//! End-to-end tests of the `smact` binary, in one test binary (one link, one
//! process start-up for the harness): each module covers one command family.

mod actuator;
mod bend;
mod bend_statics;
mod compare;
mod datasheet;
mod design;
mod fiber;
mod fiber_fit;
mod fmu;
mod frequency;
mod life;
mod main_job;
mod material;
mod optimize;
mod python;
mod reproduce;
mod shard;
mod simulate;
mod util;
mod warnings;
