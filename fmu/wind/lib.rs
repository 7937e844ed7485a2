//! The wind-source FMU's shared library: the FMI 2.0 and FMI 3.0 APIs for [`WindModel`].
use icedsection::wind::WindModel;

icedsection::export_fmi2!(WindModel);
icedsection::export_fmi3!(WindModel);
