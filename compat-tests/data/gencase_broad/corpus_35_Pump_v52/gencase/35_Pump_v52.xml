<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:37:05">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="3" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="1.5" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.004" units_comment="metres (m)">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-0.4" y="-0.6" z="-1.1" />
                <pointmax x="0.3" y="0.3" z="0.0" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound | dp</setshapemode>
                    <setmkbound mk="0" />
                    <drawfilevtk file="pump_fixed.vtk" />
                    <setmkbound mk="2" />
                    <drawfilevtk file="pump_moving.vtk" />
                    <setmkfluid mk="1" />
                    <fillbox x="0.14" y="-0.1" z="-0.39" mkbound="0">
                        <modefill>void</modefill>
                        <point x="-0.6" y="-0.39" z="-1.1" />
                        <size x="0.9" y="0.68" z="0.82" />
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="2">
                <begin mov="1" start="0.5" finish="1000" />
                <mvrotace id="1" duration="2" next="2">
                    <ace ang="500" units_comment="degrees/s^2" />
                    <velini ang="90" units_comment="degrees/s" />
                    <axisp1 x="-0.0176" y="-0.29" z="-0.7275" />
                    <axisp2 x="-0.0176" y="-0.49" z="-0.7275" />
                </mvrotace>
                <mvrotace id="2" duration="1000">
                    <ace ang="0" units_comment="degrees/s^2" />
                    <axisp1 x="-0.0176" y="-0.29" z="-0.7275" />
                    <axisp2 x="-0.0176" y="-0.49" z="-0.7275" />
                </mvrotace>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.1" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="1" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="6" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="0.9" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 10%" />
            </simulationdomain>
        </parameters>
        <particles np="1009607" nb="251427" nbf="224797" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.32" y="-0.536" z="-1.012" />
                    <posmax x="0.236" y="0.26" z="-0.068" />
                </positions>
                <fixed count="224797" id="0-224796" mkcount="1" mkvalues="10" />
                <moving count="26630" id="224797-251426" mkcount="1" mkvalues="12" />
                <fluid count="758180" id="251427-1009606" mkcount="1" mkvalues="2" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="224797" />
            <moving mkbound="2" mk="12" begin="224797" count="26630" refmotion="0" />
            <fluid mkfluid="1" mk="2" begin="251427" count="758180" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.004" units_comment="metres (m)" />
            <h value="0.0069282032303" units_comment="metres (m)" />
            <b value="128571.42857" units_comment="Pascal (Pa)" />
            <massbound value="0.000064" units_comment="kg" />
            <massfluid value="0.000064" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0.5" finish="1000" />
                <mvrotace id="1" duration="2" next="2" anglesunits="degrees">
                    <ace ang="500" units_comment="degrees/s^2" />
                    <velini ang="90" units_comment="degrees/s" />
                    <axisp1 x="-0.0176" y="-0.29" z="-0.7275" />
                    <axisp2 x="-0.0176" y="-0.49" z="-0.7275" />
                </mvrotace>
                <mvrotace id="2" duration="1000" anglesunits="degrees">
                    <ace ang="0" units_comment="degrees/s^2" />
                    <axisp1 x="-0.0176" y="-0.29" z="-0.7275" />
                    <axisp2 x="-0.0176" y="-0.49" z="-0.7275" />
                </mvrotace>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="35_Pump_v52__Dp.vtk" mk="10,12" mkbound="0,2" />
            <vtkfile name="35_Pump_v52__Actual.vtk" mk="10,12" mkbound="0,2" />
        </vtkout>
    </execution>
</case>
