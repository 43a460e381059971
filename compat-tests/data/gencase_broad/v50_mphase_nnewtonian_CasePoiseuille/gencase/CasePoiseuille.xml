<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:04">
    <casedef>
        <constantsdef>
            <gravity x="0.1" y="0" z="0" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="1" comment="Coefficient to multiply speedsystem" />
            <speedsound value="10" auto="false" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.1" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.025">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="2.1" y="0" z="1.1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <!----Phase0---->
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-2" z="0" />
                        <size x="2" y="2" z="0.5" />
                    </drawbox>
                    <!----Phase1---->
                    <setmkfluid mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-2" z="0.5" />
                        <size x="2" y="2" z="0.5" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-2" z="0.0" />
                        <size x="2" y="2" z="-0.075" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-2" z="1.0" />
                        <size x="2" y="2" z="1.075" />
                    </drawbox>
                    <shapeout file="Box" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <nnphases>%Defines non-newtonian phases parameters
                <phase mkfluid="0">
                    <rhop value="1000" comment="Density of the phase" />
                    <visco value="0.1" comment="Kinematic viscosity (or consistency index) value for phase (m2/s)" />
                    <tau_yield value="0.000" comment="Specific yield stress of phase (Pa m3/kg)" />
                    <HBP_m value="1" comment="Use 0 to reduce Newtonian liquid, order of 10 for power law and order of 100 for Bingham (sec) " />
                    <HBP_n value="1" comment="Use 1 to reduce to Newtonian, <1 for shear thinning >1 for shear thickenning " />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                </phase>
                <phase mkfluid="1">
                    <rhop value="1000" comment="Density of the phase" />
                    <visco value="0.1" comment="Kinematic viscosity (or consistency index) value for phase (m2/s)" />
                    <tau_yield value="0.000" comment="Specific yield stress of phase (Pa m3/kg)" />
                    <HBP_m value="1" comment="Use 0 to reduce Newtonian liquid, order of 10 for power law and order of 100 for Bingham (sec) " />
                    <HBP_n value="1" comment="Use 1 to reduce to Newtonian, <1 for shear thinning >1 for shear thickenning " />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                </phase>
            </nnphases>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="RheologyTreatment" value="2" comment="Reology formulation 1:Single-phase classic, 2: Single and multi-phase" />
            <parameter key="VelocityGradientType" value="1" comment="Velocity gradient formulation 1:FDA, 2:SPH" />
            <parameter key="ViscoTreatment" value="2" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS, 3:Constitutive  eq." />
            <parameter key="Visco" value="0.05" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="3" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="3" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-10" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="1.5" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="RelaxationDt" value="1.0" comment="Relaxation parameter for the viscous time step restricition(default=0.2)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="5.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="500" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="3000" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <parameter key="XPeriodicIncZ" value="0" comment="Increase of Z with periodic BC" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="3807" nb="648" nbf="648" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="-0.075" />
                    <posmax x="2" y="0" z="1.075" />
                </positions>
                <fixed count="648" id="0-647" mkcount="1" mkvalues="11" />
                <fluid count="3159" id="648-3806" mkcount="2" mkvalues="1-2" />
            </_summary>
            <fixed mkbound="1" mk="11" begin="0" count="648" />
            <fluid mkfluid="0" mk="1" begin="648" count="1539" />
            <fluid mkfluid="1" mk="2" begin="2187" count="1620" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0.1" y="0" z="0" units_comment="m/s^2" />
            <cflnumber value="0.1" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.025" units_comment="metres (m)" />
            <h value="0.035355339059" units_comment="metres (m)" />
            <b value="14285.714286" units_comment="Pascal (Pa)" />
            <massbound value="0.625" units_comment="kg" />
            <massfluid value="0.625" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CasePoiseuille_Box_Dp.vtk" mk="11" mkbound="1" />
        </vtkout>
    </execution>
</case>
