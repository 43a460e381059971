<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:11">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="1" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Politropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.0075" units_comment="metres (m)">
                <pointmin x="-0.1" y="0" z="-0.5" />
                <pointmax x="5.0" y="0" z="2.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="1" />
                    <drawbox>
                        <boxfill>left</boxfill>
                        <point x="0" y="-0.2" z="0" />
                        <size x="2" y="0.4" z="0.6" />
                    </drawbox>
                    <setmkfluid mk="2" />
                    <drawbox>
                        <boxfill>right</boxfill>
                        <point x="0" y="-0.2" z="0" />
                        <size x="2" y="0.4" z="0.6" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom</boxfill>
                        <point x="-0.5" y="-0.2" z="0" />
                        <size x="2.7" y="0.4" z="0.3" />
                    </drawbox>
                    <shapeout file="bottom" />
                    <setmkbound mk="50" />
                    <drawfilestl file="Wheel.stl" autofill="true" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.97" y="-0.2" z="0.25" />
                        <size x="0.06" y="0.4" z="0.7" />
                    </drawbox>
                    <shapeout file="wheel" />
                    <setmkfluid mk="0" />
                    <fillbox x="1.0" y="0.0" z="0.1">
                        <modefill>void</modefill>
                        <point x="0" y="-0.2" z="0" />
                        <size x="2" y="0.4" z="0.3" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <velocity mkfluid="0" x="1" y="0" z="0" />
            <densitydepth mkfluid="0" />
        </initials>
        <floatings>
            <floating mkbound="50" relativeweight="1.5" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <inout>
                <memoryresize size0="2" size="4" comment="Initial memory resize (size0) and the following memory resizes according to initial inlet/outlet particles (default=2 and 4)" />
                <determlimit value="1e+3" comment="Use 1e-3 for first_order or 1e+3 for zeroth_order (default=1e+3)" />
                <inoutzone>
                    <refilling value="1" comment="Refilling mode. 0:Simple full, 1:Simple below zsurf, 2:Advanced for reverse flows (very slow) (default=1)" />
                    <inputtreatment value="2" comment="Treatment of fluid entering the zone. 0:No changes, 1:Convert fluid (necessary for outlet), 2:Remove fluid (recommended for inlet)" />
                    <layers value="5" comment="Number of inlet/outlet particle layers" />
                    <zone2d comment="Input zone for 2-D simulations">
                        <particles mkfluid="1" direction="right" />
                    </zone2d>
                    <imposevelocity mode="0" comment="Imposed velocity 0:fixed value, 1:variable value, 2:Extrapolated velocity, 3:Interpolated velocity (default=0)">
                        <velocity v="1" comment="Uniform velocity" units_comment="m/s" />
                    </imposevelocity>
                    <imposerhop mode="2" comment="Outlet rhop 0:Imposed fixed value, 1:Hydrostatic, 2:Extrapolated from ghost nodes (default=0)" />
                    <imposezsurf mode="0" comment="Inlet Z-surface 0:Imposed fixed value, 1:Imposed variable value, 2:Calculated from fluid domain (default=0)">
                        <zsurf value="0.3" comment="Characteristic inlet Z-surface (used for Hydrostatic option)" units_comment="m" />
                    </imposezsurf>
                </inoutzone>
                <inoutzone>
                    <refilling value="1" comment="Refilling mode. 0:Simple full, 1:Simple below zsurf, 2:Advanced for reverse flows (very slow) (default=1)" />
                    <inputtreatment value="1" comment="Treatment of fluid entering the zone. 0:No changes, 1:Convert fluid (necessary for outlet), 2:Remove fluid (recommended for inlet)" />
                    <layers value="8" comment="Number of inlet/outlet particle layers" />
                    <zone2d comment="Input zone for 2-D simulations">
                        <particles mkfluid="2" direction="left" />
                    </zone2d>
                    <imposevelocity mode="0" comment="Imposed velocity 0:fixed value, 1:variable value, 2:Extrapolated velocity, 3:Interpolated velocity (default=0)">
                        <velocity v="-1" comment="Uniform velocity" units_comment="m/s" />
                    </imposevelocity>
                    <imposerhop mode="2" comment="Outlet rhop 0:Imposed fixed value, 1:Hydrostatic, 2:Extrapolated from ghost nodes (default=0)" />
                    <imposezsurf mode="0" comment="Inlet Z-surface 0:Imposed fixed value, 1:Imposed variable value, 2:Calculated from fluid domain (default=0)">
                        <zsurf value="0.3" comment="Characteristic inlet Z-surface (used for Hydrostatic option)" units_comment="m" />
                    </imposezsurf>
                </inoutzone>
            </inout>
            <chrono>
                <_savedata value="0.01" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <bodyfixed id="domain" mkbound="0" />
                <bodyfloating id="wheel" mkbound="50" />
                <link_hinge idbody1="wheel">
                    <rotpoint x="1.0" y="0" z="0.6" comment="Point for rotation" />
                    <rotvector x="0.0" y="1.0" z="0.0" comment="Vector direction for rotation" />
                    <stiffness value="0.0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0.0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="1" comment="Saves particle position using double precision (default=0)" />
            <parameter key="Boundary" value="1" comment="Boundary method 1:DBC, 2:mDBC (default=1)" />
            <parameter key="SlipMode" value="1" comment="Slip mode for mDBC 1:DBC vel=0, 2:No-slip, 3:Free slip (default=1)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.05" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="1.5" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="4" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** Allowed %/100 of fluid particles out the domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="500" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1500" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="13050" nb="2579" nbf="308" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.1" y="0" z="0.0025" />
                    <posmax x="2.2025" y="0" z="0.9475" />
                </positions>
                <fixed count="308" id="0-307" mkcount="1" mkvalues="10" />
                <floating count="2271" id="308-2578" mkcount="1" mkvalues="60" />
                <fluid count="10471" id="2579-13049" mkcount="3" mkvalues="1-3" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="308" />
            <floating mkbound="50" mk="60" begin="308" count="2271">
                <massbody value="191.616" units_comment="kg" />
                <masspart value="0.05625" units_comment="kg" />
                <center x="1.00014" y="0" z="0.600139" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="3.38175" v12="0" v13="0.000926011" />
                    <values v21="0" v22="6.76351" v23="0" />
                    <values v31="0.000926011" v32="0" v33="3.38175" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="2579" count="10311" />
            <fluid mkfluid="1" mk="2" begin="12890" count="80" />
            <fluid mkfluid="2" mk="3" begin="12970" count="80" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.0075" units_comment="metres (m)" />
            <h value="0.010606601718" units_comment="metres (m)" />
            <b value="560571.42857" units_comment="Pascal (Pa)" />
            <massbound value="0.05625" units_comment="kg" />
            <massfluid value="0.05625" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseCurrentWheel_bottom_Dp.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseCurrentWheel_bottom_Actual.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseCurrentWheel_wheel_Dp.vtk" mk="60" mkbound="50" />
            <vtkfile name="CaseCurrentWheel_wheel_Actual.vtk" mk="60" mkbound="50" />
        </vtkout>
    </execution>
</case>
