//! The front end's input limits, each at the limit and one past it: the nesting of instances,
//! the length of a chain of `extends`, the size of a base file read from disk, what a base may
//! be (a regular file), the depth and size of an expression, and the size of symbolic products.

use model_frontend::compose::{MAX_EXTENDS, MAX_NESTING};
use model_frontend::{check, check_with, Code, FsLoader, MemoryLoader, MAX_FILE_BYTES};

/// A one-mass model whose stiffness is `k`.
fn stiffness(k: &str) -> String {
    format!(
        "vehicle q \"q\"\nparam m = 1000 [kg] \"m\"\nparam k = 200 [(N/m)^(1/2)] \"the square root of a stiffness\"\n\
         body car: rigid {{ mass = m bounce z }}\ninput w at 0\n\
         vertical s {{ between car and w at = 0 stiffness = k * {k} }}\noutput top on car at 0\n"
    )
}

/// The message of the one error of `text`, which must be E0012.
fn limit_error(text: &str) -> String {
    let d = check("q.rv", text).unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
    assert_eq!(d.errors[0].code, Code::LimitExceeded, "{d}");
    d.errors[0].message.clone()
}

#[test]
fn expressions_nest_64_levels_and_have_1024_nodes() {
    // The expression itself is the first level: 63 parentheses around it, the limit.
    let nested = |n: usize| stiffness(&format!("{}k{}", "(".repeat(n), ")".repeat(n)));
    check("q.rv", &nested(63)).expect("at the limit");
    assert!(limit_error(&nested(64)).contains("nested deeper than 64"));
    // `k * (k + k + .. + k)`: n + 1 operands, n - 1 additions, a product and the
    // parenthesised group.
    let sum = |n: usize| stiffness(&format!("({})", vec!["k"; n].join(" + ")));
    check("q.rv", &sum(511)).expect("1024 nodes, the limit");
    assert!(limit_error(&sum(512)).contains("more than 1024 operands and operators"));
}

#[test]
fn a_chain_of_extends_is_at_most_32_files() {
    let chain = |n: usize| -> Vec<(String, String)> {
        (0..n)
            .map(|i| {
                let text = if i + 1 == n {
                    stiffness("k")
                } else {
                    format!("vehicle f{i} \"\"\nextends \"f{}.rv\"\n", i + 1)
                };
                (format!("f{i}.rv"), text)
            })
            .collect()
    };
    let run = |files: &[(String, String)]| {
        let mut loader = MemoryLoader::new(files.iter().map(|(n, t)| (n.as_str(), t.as_str())));
        check_with("f0.rv", &files[0].1, &mut loader)
    };
    run(&chain(MAX_EXTENDS)).expect("at the limit");
    let d = run(&chain(MAX_EXTENDS + 1)).unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(
        d.errors[0].message.contains("more than 32 files deep"),
        "{d}"
    );
}

/// A chain of `depth` assemblies, each using the one before, the innermost holding a body.
fn nested(depth: usize) -> String {
    let mut s = String::from(
        "vehicle n \"nested\"\nparam m = 1 [kg] \"m\"\nparam k = 1 [N/m] \"k\"\ninput w at 0\n\
         assembly a0(g) { body b: rigid { mass = m bounce z }\n\
         vertical s { between b and g at = 0 stiffness = k } }\n",
    );
    for i in 1..depth {
        s += &format!("assembly a{i}(g) {{ use a{} x(g = g) }}\n", i - 1);
    }
    s += &format!(
        "use a{} top(g = w)\noutput o on top.{}b at 0\n",
        depth - 1,
        "x.".repeat(depth - 1)
    );
    s
}

#[test]
fn instances_nest_up_to_the_limit() {
    check("n.rv", &nested(MAX_NESTING)).expect("at the limit");
    let past = nested(MAX_NESTING + 1);
    let d = check("n.rv", &past).unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
    assert_eq!(d.errors[0].code, Code::LimitExceeded);
    assert!(
        d.errors[0].message.contains("nested more than 64 deep"),
        "{d}"
    );
    // At the innermost `use` (of a0, in a1), reached through 64 instances.
    let r = d.to_string();
    assert!(r.contains("--> n.rv:7:18"), "{r}");
    assert_eq!(r.matches("= note: in instance").count(), MAX_NESTING, "{r}");
}

#[test]
fn instances_nested_thousands_deep_are_refused_quickly() {
    let start = std::time::Instant::now();
    let d = check("n.rv", &nested(5000)).unwrap_err();
    assert_eq!(d.errors.len(), 1, "{d}");
    assert!(start.elapsed().as_secs() < 10, "{:?}", start.elapsed());
}

/// A scratch directory holding `v.rv`, which extends `base.rv`.
fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("railvib-limits-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const VARIANT: &str = "vehicle v \"a variant\"\nextends \"base.rv\"\n";

fn base_of(size: usize) -> String {
    let model = "vehicle b \"\"\nparam m = 1 [kg] \"m\"\nparam k = 1 [N/m] \"k\"\n\
                 body car: rigid { mass = m bounce z }\ninput w at 0\n\
                 vertical s { between car and w at = 0 stiffness = k }\noutput o on car at 0\n";
    format!("{model}#{}\n", "x".repeat(size - model.len() - 2))
}

#[test]
fn a_base_on_disk_is_read_up_to_the_size_limit() {
    let d = scratch("size");
    std::fs::write(d.join("base.rv"), base_of(MAX_FILE_BYTES)).unwrap();
    check_with("v.rv", VARIANT, &mut FsLoader::new(&d)).expect("at the limit");
    std::fs::write(d.join("base.rv"), base_of(MAX_FILE_BYTES + 1)).unwrap();
    let e = check_with("v.rv", VARIANT, &mut FsLoader::new(&d)).unwrap_err();
    assert_eq!(e.errors.len(), 1, "{e}");
    assert_eq!(e.errors[0].code, Code::LimitExceeded);
    let r = e.to_string();
    // At the `extends`, not quoting the base.
    assert!(r.contains("--> v.rv:2:1"), "{r}");
    assert!(
        r.contains(
            "base file `base.rv`: the file is 1048577 bytes; vehicle files may be at most 1048576"
        ),
        "{r}"
    );
    assert!(!r.contains("xxx"), "{r}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// The error of checking `v.rv` with `base.rv` made by `make`.
fn base_error(name: &str, make: impl Fn(&std::path::Path)) -> String {
    let d = scratch(name);
    make(&d.join("base.rv"));
    let e = check_with("v.rv", VARIANT, &mut FsLoader::new(&d)).unwrap_err();
    std::fs::remove_dir_all(&d).unwrap();
    assert_eq!(e.errors.len(), 1, "{e}");
    assert_eq!(e.errors[0].code, Code::Extends, "{e}");
    e.to_string()
}

#[test]
fn a_base_that_is_not_a_regular_file_is_refused_by_what_it_is() {
    let r = base_error("dir", |p| std::fs::create_dir(p).unwrap());
    assert!(
        r.contains("cannot read base file `base.rv`: it is a directory"),
        "{r}"
    );
    let r = base_error("missing", |_| {});
    assert!(
        r.contains("cannot read base file `base.rv`: no such file"),
        "{r}"
    );
    #[cfg(unix)]
    {
        // A FIFO nobody writes to would block a reader for ever.
        let r = base_error("fifo", |p| {
            let ok = std::process::Command::new("mkfifo")
                .arg(p)
                .status()
                .unwrap();
            assert!(ok.success());
        });
        assert!(r.contains("it is a FIFO, not a regular file"), "{r}");
        let r = base_error("device", |p| {
            std::os::unix::fs::symlink("/dev/zero", p).unwrap();
        });
        assert!(
            r.contains("it is a character device, not a regular file"),
            "{r}"
        );
    }
}

#[test]
fn a_product_of_many_sums_stays_small() {
    // 12 sums of 10 parameters: expanded, 293 930 terms (and, copying the unexpanded factors
    // into every term, gigabytes); kept factored, a few thousand nodes.
    let params: String = (0..10)
        .map(|i| format!("param p{i} = 0.1 [] \"p\"\n"))
        .collect();
    let sum = (0..10)
        .map(|i| format!("p{i}"))
        .collect::<Vec<_>>()
        .join(" + ");
    let k = vec![format!("({sum})"); 12].join(" * ");
    let text = format!(
        "vehicle s \"sums\"\n{params}param m = 1 [kg] \"m\"\nparam k = 1 [N/m] \"k\"\nbody car: rigid {{ mass = m bounce z }}\n\
         input w at 0\nvertical s {{ between car and w at = 0 stiffness = k * {k} }}\noutput o on car at 0\n"
    );
    let model = check("s.rv", &text).expect("compiles");
    let entry = model.symbolic.k.get(0, 0);
    assert!(entry.size() < 10_000, "{}", entry.size());
    let value = entry.eval(&model.defaults());
    assert!((value - 1.0).abs() < 1e-12, "{value}");
    let d = model.symbolic.derivative(&model.vehicle, "p3").unwrap();
    let dk = d.k.get(0, 0);
    assert!(dk.size() < 50_000, "{}", dk.size());
    // d/dp3 of s^12 at s = 1: 12.
    assert!((dk.eval(&model.defaults()) - 12.0).abs() < 1e-9);
}
