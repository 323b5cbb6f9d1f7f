"""The packed Model and the Scratch buffers passed to every kernel; the named groups the
element kernels take.

``Model`` is a namedtuple of float64 arrays built once by dvpp.simulation.model.build_model
from the validated boat and scenario; column layouts are in dvpp.core.layout. ``Scratch`` holds
the preallocated work arrays, so that no kernel allocates in the time loop.

Two fields are None when a build does not use them, so that numba compiles their code out
(it prunes the branches on a None argument): ``wave`` in calm water (the sea's code) and
``strip_model`` when no appendage is on the strip model.

The element kernels take a few named groups instead of long positional lists, built in
``total_loads`` from the Model and Scratch fields (:func:`appendage_data` ...): the packed
data of an element kind (``HullData``, ``AppendageData``), its scratch (``HullWork``,
``AppendageWork``) and the sea's parameters, phase scratch and probes (``SeaData``).
"""

from collections import namedtuple

import numpy as np

Model = namedtuple(
    "Model",
    [
        "body",  # (N_BODY,) scalars, see layout.B_*
        "inertia",  # (3, 3) rigid-body inertia about CG in Rb [kg m^2]
        "minv",  # (6, 6) inverse of the generalised mass M_rb + A
        "damping",  # (6, 6) linear damping matrix B [SI], tau -= B nu
        "locked",  # (6,) 1.0 for a locked DOF (surge, sway, heave, roll, pitch, yaw)
        "hull_par",  # (n_hull, N_HULL_PAR)
        "hull_tab",  # (n_hull, nz, ntheta, nphi, n_out) hydrostatic tables
        "hull_rr_fn",  # (n_hull, n_rr) Froude numbers of the residuary table
        "hull_rr",  # (n_hull, n_rr) residuary resistance / weight
        "app_par",  # (n_app, N_APP_PAR)
        "strip",  # (n_strip, N_STRIP_PAR)
        "ll_s",  # (n_app, n_s) s_start nodes of the lifting-line tables [m]
        "ll_k",  # (n_app, size) flattened K and D K tables (dvpp.preprocess.lifting_line)
        "sail_par",  # (n_sail, N_SAIL_PAR), sails then windage elements
        "sail_awa",  # (n_sail, n_tab) AWA grid [rad]
        "sail_cl",  # (n_sail, n_tab)
        "sail_cd",  # (n_sail, n_tab)
        "wind_par",  # (N_WIND_PAR,)
        "wind_t",  # (n_wind,) time table [s]
        "wind_f",  # (n_wind,) speed factor [-]
        "wind_d",  # (n_wind,) direction change [rad]
        "ctrl_t",  # (n_ctrl, n_pts) control schedule times [s]
        "ctrl_v",  # (n_ctrl, n_pts) control schedule values [rad or -]
        "ctrl_n",  # (n_ctrl,) number of schedule points
        "impulse",  # (n_imp, 8) t_start, t_end [s], force (3) [N], moment (3) [N m] in Rb
        "dirac",  # (n_dirac, 3) time [s], DOF index, displacement [m or rad]
        "hull_st",  # (n_hull, n_st, N_HS) added-volume Froude-Krylov stations (hull_waves)
        "hull_fk",  # (n_hull, n_panel, N_FK) pressure Froude-Krylov panels (hull_waves)
        "wave",  # (N_WAVE_COL, n_comp) sea components, one column each (dvpp.core.waves); None in
        # calm water (the sea's code is compiled out)
        "wave_par",  # (N_WAVE_PAR,) depth, ramp, components, sums of A, A k, A k^2 (WP_*)
        # 2D+t dynamic lift (dvpp.core.planing_hull)
        "plan_sec",  # (n_hull, n_sec, N_PS) 2D+t sections, bow to transom (layout.PS_*)
        "gmass",  # (6, 6) the generalised mass M_rb + A whose inverse is minv [SI]
        # circulation lag of the lifting surfaces (dvpp.core.internal)
        "lag_par",  # (n_lag, N_LAG_PAR) circulation-lagged lifting surfaces (dvpp.core.internal)
        # hull radiation (dvpp.core.radiation)
        "rad_hull",  # (n_rad, N_RAD_HULL) radiating hulls (layout.RH_*)
        "rad_pair",  # (n_pair, N_RAD_PAIR) their fitted DOF pairs (layout.RP_*)
        "rad_a",  # (n_mem, max order) rows of the pairs' state matrices A_n [1/s]
        "rad_b",  # (n_mem,) the pairs' input vectors B_n
        "rad_c",  # (n_mem,) the pairs' output vectors C_n [SI]
        "rad_mass",  # (max(n_rad, 1), 6, 6) A_inf or A(omega_e) of each radiating hull [SI]
        "rad_damp",  # (max(n_rad, 1), 6, 6) B(omega_e) (model constant) or 0 [SI]
        # (len(KINDS), 2) first element and number of elements of each kind, in the order of
        # dvpp.elements.registry.KINDS (layout.K_*): the rows of scr.elem and scr.diag
        "elem_span",
        # appendage load models (dvpp.core.appendage): None when no appendage is on the strip
        # model, else (1,) (its kernel is then compiled in)
        "strip_model",
        # controllers (dvpp.core.controllers): one row per control law or actuator (layout.CL_*)
        "ctrl_law",
        "ctrl_tab",  # (n_tab, n_pts) the laws' seeded noise samples and gain schedules
        # None when there is no control law or actuator (the schedule alone: the laws' code is
        # then compiled out), else (1,)
        "ctrl_model",
        # response-surface tables of element loads (dvpp.core.table, layout.TP_*, AX_*)
        "tab_par",  # (n_tab, N_TP) one row per table element
        "tab_ax",  # (n_tab, NAX_MAX, N_AX) its input axes
        "tab_grid",  # (n_nodes,) the axes' nodes, concatenated [SI]
        "tab_val",  # (n_values,) the node values, each table in C order, outputs last [SI]
        "tab_pts",  # (n_pts, 4) appendage probe points (x, y, z [m] in Rb, weight [m^2])
        # None when no element is on a table, else (1,) (dvpp.core.table is then compiled in)
        "table_model",
    ],
)

#: The packed hulls (dvpp.core.hull.all_hull_loads).
HullData = namedtuple("HullData", ["hull_par", "hull_tab", "hull_rr_fn", "hull_rr", "hull_st",
                                   "hull_fk", "plan_sec", "rad_hull", "rad_pair", "rad_c",
                                   "rad_mass", "rad_damp"])
#: The hulls' scratch.
HullWork = namedtuple("HullWork", ["hyd", "lo", "step", "plan_z", "plan_work", "plan_out",
                                   "plan_load", "hull_a", "hull_wet", "rad_in", "rad_load", "oob"])
#: The packed appendages (dvpp.core.appendage.all_appendage_loads).
AppendageData = namedtuple("AppendageData", ["app_par", "strip", "ll_s", "ll_k", "lag_par"])
#: The appendages' scratch: control rotation (3, 3), the eq. 53-57 work (3, 3), the controlled
#: strip geometry (layout.G_*) and the controls it is for, the work rows (layout.SW_*), the
#: per-strip load shape (LD_*), the lag inputs (LS_*) and the lagged surfaces' alpha_qs, U.
AppendageWork = namedtuple("AppendageWork", ["rot", "angle_work", "geo", "geo_ctrl",
                                             "strip_work", "strip_load", "strip_lag", "lag_qs"])
#: The packed sails and windage elements and their coefficient tables (dvpp.core.sail).
SailData = namedtuple("SailData", ["sail_par", "sail_awa", "sail_cl", "sail_cd"])
#: The packed table elements (dvpp.core.table.all_table_loads).
TableData = namedtuple("TableData", ["tab_par", "tab_ax", "tab_grid", "tab_val", "tab_pts"])
#: Their scratch: the query (NAX_MAX,), the outputs (6,), the stencil buffer, the per-axis
#: stencil (NAX_MAX, 6), the out-of-domain counts (n_tab, NAX_MAX), a 3x3 work matrix and
#: each table's last inputs (n_tab, NAX_MAX).
TableWork = namedtuple("TableWork", ["q", "out", "buf", "axw", "oob", "rot", "qlog"])
#: The sea's parameters (dvpp.core.waves WP_*), phase scratch and the elements' probes.
SeaData = namedtuple("SeaData", ["wave_par", "cs", "strip_probe", "fk_probe", "plan_probe"])

Scratch = namedtuple(
    "Scratch",
    [
        "r_0b",  # (3, 3) body -> earth rotation
        "rot",  # (3, 3) appendage control rotation
        "work",  # (3, 3) eq. 53-57 work matrix
        "ctrl",  # (n_ctrl,) current control values (scheduled, at the current stage time)
        "lock_value",  # (6,) constrained rate of each locked DOF [m/s or rad/s]
        "hyd",  # (n_out,) hydrostatic interpolation output
        "lo",  # (3,)
        "step",  # (3,)
        "tau",  # (6,) total load
        "acc",  # (6,) body accelerations
        "ka",  # (6, 6) constraint rows
        "ks",  # (6, 8) constraint system
        "elem",  # (n_elem, 6) per-element loads in Rb about CG
        "diag",  # (n_elem, N_DIAG) per-element diagnostics
        "oob",  # (n_elem,) count of evaluations outside a table's domain
        "strip_geo",  # (n_strip, 12) controlled strip geometry (dvpp.core.appendage)
        "strip_ctrl",  # (n_app, 3) controls the cached geometry was computed for
        "strip_work",  # (N_STRIP_WORK, n_strip) lifting-line work columns (dvpp.core.lifting_line)
        "strip_load",  # (n_strip, N_STRIP_LOAD) per-strip load shape, when want_diag (LD_*)
        "x_run",  # (n_states(model),) state advanced by the integrator
        "x_stage",  # (n_states(model),) state at an RK4 stage
        "k",  # (n_states(model),) slope of the current RK4 stage
        "k_sum",  # (n_states(model),) weighted sum of the RK4 slopes
        "wave_cs",  # (6, max(n_comp, 1)) cos, sin of each wave component's phase and 2 steps
        # the probes of the sea (dvpp.core.waves, "Probes"; N_PROBE_COL columns, empty: NaN)
        "strip_probe",  # (n_strip, .) one per appendage strip
        "fk_probe",  # (n_hull * n_st, .) one per added-volume station, hull h's from h * n_st
        "plan_probe",  # (n_hull * n_sec, N_PLAN_PROBE_COL) one per 2D+t keel-line node, hull h's
        # from h * n_sec, with the rigid geometry of the node's sections
        # 2D+t dynamic lift (dvpp.core.planing_hull) and the wet hulls' added mass
        "plan_z",  # (2, n_sec) zeta [m], zeta_dot [m/s] of each section of the current hull
        "plan_work",  # (N_PLAN_WORK, n_sec) planing_loads' work rows, then the keel nodes' sums
        "plan_out",  # (N_PLANING_OUT,) planing_loads' outputs
        "plan_load",  # (6,) a hull's 2D+t load in Rb about the CG [N, N m]
        "hull_a",  # (6, 6) the wet hulls' state-dependent added mass (2D+t, radiation) [SI]
        "hull_wet",  # (1,) 1.0 if such a hull is wet at the current state (hull_a non-zero)
        "hull_minv",  # (6, 6) (gmass + hull_a)^-1 when hull_wet
        "hull_gj",  # (6, 12) Gauss-Jordan work of invert6
        # circulation lag (dvpp.core.internal)
        "strip_lag",  # (n_strip, N_STRIP_LAG) per-strip lag inputs and correction (LS_*)
        "lag_qs",  # (max(n_lag, 1), 2) each lagged surface's alpha_qs [rad] and speed U [m/s]
        # hull radiation (dvpp.core.radiation)
        "rad_in",  # (max(n_rad, 1), 6) each radiating hull's faded input velocities
        "rad_load",  # (6,) a radiating hull's load in Rb about the CG [N, N m]
        "ctrl_dz",  # (n_states(model),) the controller states' derivatives (dvpp.core.controllers)
        # response-surface tables (dvpp.core.table): dvpp.core.model.TableWork's arrays
        "tab_q", "tab_out", "tab_buf", "tab_axw",
        "tab_oob",  # (max(n_tab, 1), NAX_MAX) evaluations outside each table axis's domain
        "tab_rot",
        "tab_qlog",  # (max(n_tab, 1), NAX_MAX) each table's inputs at its last evaluation [SI]
    ],
)


def n_elements(model):
    """Number of elements (rows of ``scr.elem``), from the registry's element spans."""
    return int(model.elem_span[:, 1].sum())


def n_controller_states(model):
    """Number of controller states (dvpp.core.controllers), the last internal block."""
    from .controllers import n_law_states

    return n_law_states(model.ctrl_law)


def n_lag_states(model):
    """Number of circulation-lag states of ``model`` (the first internal block)."""
    from .unsteady_lift import N_LAG_STATES

    return N_LAG_STATES * model.lag_par.shape[0]


def n_internal(model):
    """Number of internal states of ``model`` (after the N_STATE body states): the
    circulation-lag block, the radiation memory block, then the controllers' states."""
    return n_lag_states(model) + model.rad_b.shape[0] + n_controller_states(model)


def n_states(model):
    """Length of the state vector the integrator advances: body plus internal states."""
    from .layout import N_STATE

    return N_STATE + n_internal(model)


def make_scratch(model):
    """Allocate the Scratch buffers matching ``model``."""
    from .layout import N_DIAG, N_STRIP_LAG, N_STRIP_LOAD, N_STRIP_WORK, N_TABLE_OUT, NAX_MAX
    from .planing import N_PLANING_OUT
    from .planing_hull import N_PLAN_PROBE_COL, N_PLAN_WORK
    from .waves import N_PROBE_COL, phase_scratch

    n_x = n_states(model)

    n_elem = n_elements(model)
    n_out = model.hull_tab.shape[-1]
    return Scratch(
        r_0b=np.zeros((3, 3)),
        rot=np.zeros((3, 3)),
        work=np.zeros((3, 3)),
        ctrl=np.zeros(max(model.ctrl_t.shape[0], 1)),
        lock_value=np.zeros(6),
        hyd=np.zeros(n_out),
        lo=np.zeros(3),
        step=np.zeros(3),
        tau=np.zeros(6),
        acc=np.zeros(6),
        ka=np.zeros((6, 6)),
        ks=np.zeros((6, 8)),
        elem=np.zeros((max(n_elem, 1), 6)),
        diag=np.zeros((max(n_elem, 1), N_DIAG)),
        oob=np.zeros(max(n_elem, 1)),
        strip_geo=np.zeros((max(model.strip.shape[0], 1), 12)),
        strip_ctrl=np.full((max(model.app_par.shape[0], 1), 3), np.nan),
        strip_work=np.zeros((N_STRIP_WORK, max(model.strip.shape[0], 1))),
        strip_load=np.zeros((max(model.strip.shape[0], 1), N_STRIP_LOAD)),
        x_run=np.zeros(n_x),
        x_stage=np.zeros(n_x),
        k=np.zeros(n_x),
        k_sum=np.zeros(n_x),
        wave_cs=phase_scratch(model.wave),
        strip_probe=np.full((max(model.strip.shape[0], 1), N_PROBE_COL), np.nan),
        fk_probe=np.full((max(model.hull_st.shape[0] * model.hull_st.shape[1], 1), N_PROBE_COL),
                         np.nan),
        plan_probe=np.full((max(model.plan_sec.shape[0] * model.plan_sec.shape[1], 1),
                            N_PLAN_PROBE_COL), np.nan),
        plan_z=np.zeros((2, max(model.plan_sec.shape[1], 2))),
        plan_work=np.zeros((N_PLAN_WORK, max(model.plan_sec.shape[1], 2))),
        plan_out=np.zeros(N_PLANING_OUT),
        plan_load=np.zeros(6),
        hull_a=np.zeros((6, 6)),
        hull_wet=np.zeros(1),
        hull_minv=np.zeros((6, 6)),
        hull_gj=np.zeros((6, 12)),
        strip_lag=np.zeros((max(model.strip.shape[0], 1), N_STRIP_LAG)),
        lag_qs=np.zeros((max(model.lag_par.shape[0], 1), 2)),
        rad_in=np.zeros((max(model.rad_hull.shape[0], 1), 6)),
        rad_load=np.zeros(6),
        ctrl_dz=np.zeros(n_x),
        tab_q=np.zeros(NAX_MAX),
        tab_out=np.zeros(N_TABLE_OUT),
        tab_buf=np.zeros(4 ** NAX_MAX * N_TABLE_OUT),
        tab_axw=np.zeros((NAX_MAX, 6)),
        tab_oob=np.zeros((max(model.tab_par.shape[0], 1), NAX_MAX)),
        tab_rot=np.zeros((3, 3)),
        tab_qlog=np.zeros((max(model.tab_par.shape[0], 1), NAX_MAX)),
    )
