//! The TetheredRotorcraft FMU's shared library: the FMI 2.0 co-simulation API for
//! [`RotorcraftModel`].
use icedsection::rotorcraft::RotorcraftModel;

icedsection::export_fmi2!(RotorcraftModel);
