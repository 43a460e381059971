<!-- Case name: hopper32deg for DF 1, 2 and 4mm -->
<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:37:14">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="197.33" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="80" auto="false" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="0.72" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
            <h value="0" auto="true" units_comment="metres (m)" />
            <b value="0" auto="true" units_comment="Pascal (Pa)" />
            <massbound value="0" auto="true" units_comment="kg" />
            <massfluid value="0" auto="true" units_comment="kg" />
        </constantsdef>
        <mkconfig boundcount="241" fluidcount="9" />
        <geometry>
            <definition dp="0.002" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-0.45" y="-0.25" z="-0.02" />
                <pointmax x="0.45" y="0.25" z="0.444" />
            </definition>
            <commands>
                <mainlist>
                    <!-- Define variables -->
                    <newvarcte Dpm="Dp" />
                    <newvarcte W="0.1" L="0.7" slidelength="0.7" />
                    <newvarcte D="0.08" slope="32" />
                    <!-- Draw surfaces without particles -->
                    <setshapemode>actual | dp | bound</setshapemode>
                    <setfrdrawmode auto="false" />
                    <setactive drawpoints="false" />
                    <move x="0" y="0" z="0" />
                    <setmkbound mk="3" />
                    <drawquadri># front
                        <point x="#-2*Dpm+Dpm/2*cosdg(slope)-slidelength*sindg(slope)" y="#W/2-Dpm/2" z="#slidelength*cosdg(slope)" />
                        <point x="#-2*Dpm+Dpm/2*cosdg(slope)" y="#W/2-Dpm/2" z="0" />
                        <point x="#2*Dpm-Dpm/2*cosdg(slope)" y="#W/2-Dpm/2" z="0" />
                        <point x="#2*Dpm-Dpm/2*cosdg(slope)+slidelength*sindg(slope)" y="#W/2-Dpm/2" z="#slidelength*cosdg(slope)" />
                    </drawquadri>
                    <drawtrianglesstrip># back
                        <point x="#-2*Dpm+Dpm/2*cosdg(slope)-slidelength*sindg(slope)" y="#-W/2+Dpm/2" z="#slidelength*cosdg(slope)" />
                        <point x="#2*Dpm-Dpm/2*cosdg(slope)+slidelength*sindg(slope)" y="#-W/2+Dpm/2" z="#slidelength*cosdg(slope)" />
                        <point x="#-2*Dpm+Dpm/2*cosdg(slope)" y="#-W/2+Dpm/2" z="0" />
                        <point x="#2*Dpm-Dpm/2*cosdg(slope)" y="#-W/2+Dpm/2" z="0" />
                    </drawtrianglesstrip>
                    <drawextrude closed="false"># sideleft
                        <point x="#2*Dpm-Dpm/2*cosdg(slope)+slidelength*sindg(slope)" y="#W/2-Dpm/2" z="#slidelength*cosdg(slope)" />
                        <point x="#2*Dpm-Dpm/2*cosdg(slope)" y="#W/2-Dpm/2" z="0" />
                        <extrude x="0" y="#-W+Dpm" z="0" />
                    </drawextrude>
                    <drawextrude closed="false"># sideright
                        <point x="#-2*Dpm+Dpm/2*cosdg(slope)-slidelength*sindg(slope)" y="#-W/2+Dpm/2" z="#slidelength*cosdg(slope)" />
                        <point x="#-2*Dpm+Dpm/2*cosdg(slope)" y="#-W/2+Dpm/2" z="0" />
                        <extrude x="0" y="#W-Dpm" z="0" />
                    </drawextrude>
                    <shapeout file="hdp" reset="true" />
                    <!-- Draw surfaces with particles -->
                    <matrixreset />
                    <setfrdrawmode auto="true" />
                    <setactive drawpoints="true" />
                    <rotate ang="#-slope" x="-0.0" y="1.0" z="-0.0" />
                    <move x="#2*Dpm" y="0" z="0.0004" />
                    <setmkbound mk="0" />
                    <setdrawmode mode="full" />
                    <drawbox objname="rightslide">
                        <boxfill>solid</boxfill>
                        <point x="0" y="#-W/2" z="0" />
                        <size x="#Dpm*2" y="#W" z="#slidelength" />
                    </drawbox>
                    <matrixreset />
                    <rotate ang="#slope" x="-0.0" y="1.0" z="-0.0" />
                    <move x="#-4*Dpm" y="0" z="0.0004" />
                    <setmkbound mk="1" />
                    <setdrawmode mode="full" />
                    <drawbox objname="leftslide">
                        <boxfill>solid</boxfill>
                        <point x="0" y="#-W/2" z="0.0" />
                        <size x="#Dpm*2" y="#W" z="#slidelength" />
                    </drawbox>
                    <matrixreset />
                    <setmkbound mk="2" />
                    <setdrawmode mode="full" />
                    <drawbox>
                        <boxfill>front|back</boxfill>
                        <point x="#-L/2" y="#-W/2" z="0" />
                        <endpoint x="#L/2" y="#W/2" z="#slidelength*cosdg(slope)" />
                        <layers vdp="0" />
                    </drawbox>
                    <setmkbound mk="4" />
                    <setdrawmode mode="full" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="#-4*Dpm" y="#-W/2" z="-0.0075" />
                        <size x="#8*Dpm" y="#W" z="0.005" />
                    </drawbox>
                    <!-- fluid part -->
                    <setmkfluid mk="0" />
                    <fillbox x="0" y="0" z="0.1">
                        <modefill>void</modefill>
                        <point x="-0.4" y="-0.3" z="#2*Dpm" />
                        <size x="0.8" y="0.6" z="0.409" />
                        <!-- H = 409 mm after initial settlement -->
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <setnormalinvert invert="false" />
        <normals>
            <distanceh value="2.0" />
            <geometryfile file="hopper_32deg_hdp_Actual.vtk" />
            <svshapes value="1" />
        </normals>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0.0" y="0.0" z="0.0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="0.1" next="0">
                    <vel x="#(0.030-0.005)/2*10" y="0.0" z="#(0.030-0.005)/2/tandg(slope)*10" units_comment="m/s" />
                </mvrect>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0.0" y="0.0" z="0.0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="0.1" next="0">
                    <vel x="#-(0.030-0.005)/2*10" y="0.0" z="#(0.030-0.005)/2/tandg(slope)*10" units_comment="m/s" />
                </mvrect>
            </objreal>
            <objreal ref="4">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0.0" y="0.0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="0.1" next="0">
                    <vel x="1.0" y="0" z="0" units_comment="m/s" />
                </mvrect>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <hypoplasticity>
                <phase mkfluid="0">% DF-1mm
                    <visco value="0.2" comment="Artificial viscosity regularization \alpha" />
                    <rhop value="197.33" comment="Bulk density of the phase" />
                    <csound value="80" comment="sound velocity of the material, k = LAMBA+2g/3=1.67E11, cs = sqrt(k/rho)=" />
                    <Hypo_angle value="55" comment="" />
                    <Hypo_hs value="9.58e4" comment="" />
                    <Hypo_n value="0.324" comment="..." />
                    <Hypo_ed0 value="0.758" comment="..." />
                    <Hypo_ec0 value="0.951" comment="..." />
                    <Hypo_ei0 value="1.046" comment="..." />
                    <Hypo_alpha value="0.2" comment="..." />
                    <Hypo_beta value="1.0" comment="..." />
                    <Hypo_initStres_x value="-10.0" />
                    <Hypo_initStres_y value="-10.0" />
                    <Hypo_initStres_z value="-10.0" />
                    <Hypo_rhoparticle value="385" comment="physical particle density of the phase" />
                    <Hypo_voidRatio value="0.951" comment="Initial void ratio of the material, = rho_s/rho_bulk - 1" />
                    <Hypo_wallfriction value="0.251" comment="friction angle is 14.1 degree" />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                </phase>
            </hypoplasticity>
            <initialize>
                <boundnormal_set mkbound="4">
                    <normal x="0" y="0" z="1" />
                    <corner v="false" />
                </boundnormal_set>
            </initialize>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="Boundary" value="2" comment="Boundary method 1:DBC, 2:mDBC(default=1)" />
            <parameter key="SlipMode" value="5" comment="Slip mode for mDBC 1:DBC vel=0, 2:No-slip, 3:Free slip, 4:frictional slip - Soleimani, 5:frictional slip - Zhan, 6: noslip zhan, 7: freeslip zhan" />
            <parameter key="RheologyTreatment" value="2" comment="Rheology formulation 1:Single-phase classic, 2: Single and multi-phase" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VelocityGradientType" value="2" comment="Velocity gradient formulation 1:FDA, 2:SPH" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="4" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.2" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="0" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 1:SPH, 2:DEM, 3:CHRONO (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="#DtIni" value="0.0001" comment="Initial time step (default=h/speedsound)" units_comment="seconds" />
            <parameter key="#DtMin" value="1e-05" comment="Minimum time step (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeInitGravity" value="0.5" comment="Time to gradually apply gravity from zero" units_comment="seconds" />
            <parameter key="TimeMax" value="6" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.06" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="0" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="500" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default - 0.1" y="default - 0.1" z="default - 0.01" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default + 0.1" y="default + 0.1" z="default + 1.2" />
            </simulationdomain>
        </parameters>
        <particles np="1571040" nb="234712" nbf="155844" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.35" y="-0.05" z="-0.0075" />
                    <posmax x="0.35" y="0.05" z="0.443233" />
                </positions>
                <fixed count="155844" id="0-155843" mkcount="1" mkvalues="12" />
                <moving count="78868" id="155844-234711" mkcount="3" mkvalues="10-11,14" />
                <fluid count="1336328" id="234712-1571039" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="2" mk="12" begin="0" count="155844" />
            <moving mkbound="0" mk="10" begin="155844" count="38516" refmotion="0" />
            <moving mkbound="1" mk="11" begin="194360" count="38516" refmotion="1" />
            <moving mkbound="4" mk="14" begin="232876" count="1836" refmotion="2" />
            <fluid mkfluid="0" mk="1" begin="234712" count="1336328" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="197.33" units_comment="kg/m^3" />
            <dp value="0.002" units_comment="metres (m)" />
            <h value="0.0024941531629" units_comment="metres (m)" />
            <b value="180416" units_comment="Pascal (Pa)" />
            <massbound value="0.00000157864" units_comment="kg" />
            <massfluid value="0.00000157864" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="D" value="0.08" />
            <varnum name="Dpm" value="0.002" />
            <varnum name="L" value="0.7" />
            <varnum name="VResId" value="0" />
            <varnum name="W" value="0.1" />
            <varnum name="slidelength" value="0.7" />
            <varnum name="slope" value="32" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="0.1">
                    <vel x="0.125" y="0" z="0.200042" units_comment="m/s" />
                </mvrect>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="0.1">
                    <vel x="-0.125" y="0" z="0.200042" units_comment="m/s" />
                </mvrect>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="0.1">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="hopper_32deg_hdp_Dp.vtk" mk="13" mkbound="3" />
            <vtkfile name="hopper_32deg_hdp_Actual.vtk" mk="13" mkbound="3" />
            <vtkfile name="hopper_32deg__Dp.vtk" mk="10-12,14" mkbound="0-2,4" />
            <vtkfile name="hopper_32deg__Actual.vtk" mk="10-12,14" mkbound="0-2,4" />
        </vtkout>
    </execution>
</case>
