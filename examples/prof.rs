use railvib::model_runtime::modal::ModalForm;
use railvib::model_runtime::modes::{check, eigen, modes};
use railvib::model_runtime::DynModel;
use std::hint::black_box;
fn t<F: FnMut()>(name: &str, mut f: F) {
    let n = 20000;
    let s = std::time::Instant::now();
    for _ in 0..n {
        f();
    }
    println!(
        "{name}: {:.2} us",
        s.elapsed().as_secs_f64() / n as f64 * 1e6
    );
}
fn main() {
    let m = railvib::models::find("flexible").unwrap();
    let info = m.info();
    let sys = m.build_dyn(&[("zeta_c", 0.15)]).unwrap();
    let dense = sys.to_dyn();
    t("build", || {
        black_box(m.build_dyn(&[("zeta_c", 0.15)]).unwrap());
    });
    t("to_dyn", || {
        black_box(sys.to_dyn());
    });
    t("check", || {
        black_box(check(&dense, &info.dofs, &info.inputs, &info.outputs).unwrap());
    });
    t("eigen", || {
        black_box(eigen(&dense, &info.dofs).unwrap());
    });
    let eig = eigen(&dense, &info.dofs).unwrap();
    t("modes", || {
        black_box(modes(&dense, &eig, &info.dofs).unwrap());
    });
    t("modal", || {
        black_box(ModalForm::new(&dense, &eig));
    });
    let mf = ModalForm::new(&dense, &eig);
    t("selfcheck", || {
        black_box(mf.check(sys.as_ref()));
    });
    let n = 7;
    let chol = dense.m.clone().cholesky().unwrap();
    let mk = chol.solve(&dense.k);
    let mc = chol.solve(&dense.c);
    let mut rows = vec![0.0; 196];
    for i in 0..n {
        rows[i * 14 + n + i] = 30.0;
        for j in 0..n {
            rows[(n + i) * 14 + j] = -mk[(i, j)] / 30.0;
            rows[(n + i) * 14 + n + j] = -mc[(i, j)];
        }
    }
    t("hqr", || {
        black_box(railvib::model_runtime::hqr::eigenvalues(14, &rows));
    });
}
#[allow(dead_code)]
fn unused() {}
