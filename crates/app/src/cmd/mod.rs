//! One module per command: its request (the clap arguments, plain data) and
//! the function that turns it into a [`crate::Study`].

pub mod actuator;
pub mod bend;
pub mod common;
pub mod compare;
pub mod datasheet;
pub mod design;
pub mod fiber;
pub mod fmu;
pub mod frequency;
pub mod main_job;
pub mod material;
pub mod merge;
pub mod monte_carlo;
pub mod optimize;
pub mod reproduce;
pub mod simulate;
pub mod tolerance;
