//! The wind-source FMU's shared library: the FMI 2.0 co-simulation API for [`WindModel`].
use icedsection::wind::WindModel;

icedsection::export_fmi2!(WindModel);
