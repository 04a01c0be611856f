//! The `railvib` binary: the library's command line ([`railvib::cli::main`]).

fn main() {
    std::process::exit(railvib::cli::main(std::env::args_os()));
}
