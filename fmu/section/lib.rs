//! The section FMU's shared library: the FMI 2.0 and FMI 3.0 APIs for [`SectionModel`].
use icedsection::section::SectionModel;

icedsection::export_fmi2!(SectionModel);
icedsection::export_fmi3!(SectionModel);
