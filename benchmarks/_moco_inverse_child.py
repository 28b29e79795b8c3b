"""MocoInverse on a model and motion, run as a file in a child process (never imported: the opensim wheel's CasADi
clashes with PyPI casadi). Usage: ``python _moco_inverse_child.py MODEL.osim IK.mot GRF.xml T0 T1 MESH OUT.json [rigid|compliant]``.

DeGroote–Fregly muscles replacing the model's, rigid tendons (the default; ``compliant``: every tendon compliant,
its dynamics in DeGroote's implicit mode, ``ModOpTendonComplianceDynamicsModeDGF("implicit")``), passive fibre
forces ignored, active force–length width scaled 1.5 (the MocoInverse example's settings), reserves of optimal force 1 on every coordinate, the
ground reaction forces applied, kinematics low-passed at 6 Hz. Writes the wall time of ``solve`` (model
processing included), its CPU time (every thread of the process), convergence, IPOPT's iterations and the solved muscle excitations (``time``, ``controls``:
muscle name -> values) to OUT.json.
"""
import json
import sys
import time


def main(model, ik, grf, t0, t1, mesh, out, tendon="rigid"):
    import opensim as osim

    osim.Logger.setLevelString("error")
    inverse = osim.MocoInverse()
    processor = osim.ModelProcessor(model)
    processor.append(osim.ModOpAddExternalLoads(grf))
    if tendon == "rigid":
        processor.append(osim.ModOpIgnoreTendonCompliance())
    processor.append(osim.ModOpReplaceMusclesWithDeGrooteFregly2016())
    processor.append(osim.ModOpIgnorePassiveFiberForcesDGF())
    processor.append(osim.ModOpScaleActiveFiberForceCurveWidthDGF(1.5))
    if tendon == "compliant":
        processor.append(osim.ModOpTendonComplianceDynamicsModeDGF("implicit"))
    processor.append(osim.ModOpAddReserves(1.0))
    inverse.setModel(processor)
    table = osim.TableProcessor(ik)
    table.append(osim.TabOpLowPassFilter(6))
    table.append(osim.TabOpUseAbsoluteStateNames())
    inverse.setKinematics(table)
    inverse.set_initial_time(float(t0))
    inverse.set_final_time(float(t1))
    inverse.set_mesh_interval(float(mesh))
    inverse.set_kinematics_allow_extra_columns(True)
    clock, cpu = time.perf_counter(), time.process_time()
    solution = inverse.solve()
    seconds, cpu_seconds = time.perf_counter() - clock, time.process_time() - cpu
    moco = solution.getMocoSolution()
    if moco.isSealed():
        moco.unseal()
    times = moco.getTimeMat()
    controls = moco.getControlsTrajectoryMat()
    names = list(moco.getControlNames())
    excitations = {name.rsplit("/", 1)[-1]: [float(controls[i, k]) for i in range(controls.shape[0])]
                   for k, name in enumerate(names) if not name.rsplit("/", 1)[-1].startswith("reserve")}
    with open(out, "w", encoding="utf-8") as fh:
        json.dump({"tendon": tendon, "seconds": seconds, "cpu_seconds": cpu_seconds, "success": bool(moco.success()), "status": moco.getStatus(),
                   "iterations": int(moco.getNumIterations()), "time": [float(v) for v in times],
                   "controls": excitations}, fh)


if __name__ == "__main__":
    if len(sys.argv) not in (8, 9) or (len(sys.argv) == 9 and sys.argv[8] not in ("rigid", "compliant")):
        raise SystemExit(__doc__.splitlines()[1])
    main(*sys.argv[1:9])
