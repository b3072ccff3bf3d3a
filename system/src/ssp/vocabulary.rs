//! The names an SSP file is written and read with: the namespaces of SSP 1.0, and the types
//! of the annotations we read (the Open Simulation Platform's and ours).

/// The `type` of the SSD annotation holding the master settings SSP has no place for.
pub const QUADFMI_ANNOTATION: &str = "org.quadfmi";
/// The namespace of the elements of [`QUADFMI_ANNOTATION`] (prefix `quadfmi:`).
pub const QUADFMI_NAMESPACE: &str = "urn:org.quadfmi";
/// The `type` of the Open Simulation Platform's annotations.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

/// SSP 1.0's system structure description namespace (prefix `ssd:`).
pub const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// SSP 1.0's common namespace (prefix `ssc:`).
pub const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// SSP 1.0's parameter values namespace (prefix `ssv:`).
pub const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The Open Simulation Platform's annotation namespace (prefix `osp:`).
pub const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
