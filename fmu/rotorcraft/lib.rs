//! The TetheredRotorcraft FMU's shared library: the FMI 2.0 and FMI 3.0 APIs for
//! [`RotorcraftModel`].
use icedsection::rotorcraft::RotorcraftModel;

icedsection::export_fmi2!(RotorcraftModel);
icedsection::export_fmi3!(RotorcraftModel);
