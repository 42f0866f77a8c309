//! Packing fraction of mixtures: de Larrard's compressible packing model ([`cpm`]), Yu and
//! Standish's linear packing model ([`yu_standish`]) and the Furnas limit ([`furnas`]).

pub mod cpm;
pub mod furnas;
pub mod yu_standish;
