<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:05">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0.4" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="248" fluidcount="2" />
        <geometry>
            <definition dp="0.005" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="2" y="0" z="2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <_setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>left|bottom|right</boxfill>
                        <point x="0.0" y="-0.1" z="0" />
                        <size x="0.7" y="0.2" z="1.0" />
                    </drawbox>
                    <setmkbound mk="20" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.1" y="-0.1" z="0.3" />
                        <size x="0.1" y="0.2" z="0.1" />
                    </drawbox>
                    <setmkbound mk="21" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.35" y="-0.1" z="0.3" />
                        <size x="0.24" y="0.2" z="0.03" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="0.4" y="0" z="0.04">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="-1" />
                        <size x="1" y="2" z="1.5" />
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="20" relativeweight="2">
                <linearvel>
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="2.5" x="0" y="0" z="0.3" />
                    <vel time="3.7" x="0" y="0" z="0.3" />
                    <vel time="4.0" x="0" y="0" z="0" />
                    <vel time="5.0" x="0" y="0" z="0" />
                    <vel time="5.5" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="10.0" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="13" x="none" y="none" z="none" />
                </linearvel>
                <angularvel>
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="4" x="0" y="0" z="0" />
                    <vel time="4" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="11.2" x="none" y="none" z="none" />
                </angularvel>
            </floating>
            <floating mkbound="21" relativeweight="2">
                <linearvel>
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="2.5" x="0" y="0" z="0.3" />
                    <vel time="3.7" x="0" y="0" z="0.3" />
                    <vel time="4.0" x="0" y="0" z="0" />
                    <vel time="5.0" x="0" y="0" z="0" />
                    <vel time="5.5" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="10.0" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="13" x="none" y="none" z="none" />
                </linearvel>
                <angularvel>
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="4" x="0" y="0" z="0" />
                    <vel time="4" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="11.2" x="none" y="none" z="none" />
                </angularvel>
            </floating>
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.05" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="16" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="14302" nb="1137" nbf="541" mkboundfirst="3" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="0.7" y="0" z="1" />
                </positions>
                <fixed count="541" id="0-540" mkcount="1" mkvalues="3" />
                <floating count="596" id="541-1136" mkcount="2" mkvalues="23-24" />
                <fluid count="13165" id="1137-14301" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="3" begin="0" count="541" />
            <floating mkbound="20" mk="23" begin="541" count="361">
                <massbody value="18.05" units_comment="kg" />
                <masspart value="0.025" units_comment="kg" />
                <center x="0.15" y="0" z="0.35" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0135375" v12="0" v13="-3.03577e-19" />
                    <values v21="0" v22="0.027075" v23="0" />
                    <values v31="-3.03577e-19" v32="0" v33="0.0135375" />
                </inertia>
                <linearvel units_comment="m/s">
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="2.5" x="0" y="0" z="0.3" />
                    <vel time="3.7" x="0" y="0" z="0.3" />
                    <vel time="4" x="0" y="0" z="0" />
                    <vel time="5" x="0" y="0" z="0" />
                    <vel time="5.5" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="10" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="13" x="none" y="none" z="none" />
                </linearvel>
                <angularvel units_comment="rad/s">
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="4" x="0" y="0" z="0" />
                    <vel time="4" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="11.2" x="none" y="none" z="none" />
                </angularvel>
            </floating>
            <floating mkbound="21" mk="24" begin="902" count="235">
                <massbody value="11.75" units_comment="kg" />
                <masspart value="0.025" units_comment="kg" />
                <center x="0.47" y="0" z="0.315" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0005875" v12="0" v13="2.1684e-20" />
                    <values v21="0" v22="0.0546375" v23="0" />
                    <values v31="2.1684e-20" v32="0" v33="0.05405" />
                </inertia>
                <linearvel units_comment="m/s">
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="2.5" x="0" y="0" z="0.3" />
                    <vel time="3.7" x="0" y="0" z="0.3" />
                    <vel time="4" x="0" y="0" z="0" />
                    <vel time="5" x="0" y="0" z="0" />
                    <vel time="5.5" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="10" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0.3" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="13" x="none" y="none" z="none" />
                </linearvel>
                <angularvel units_comment="rad/s">
                    <vel time="0" x="none" y="none" z="none" />
                    <vel time="2" x="0" y="0" z="0" />
                    <vel time="4" x="0" y="0" z="0" />
                    <vel time="4" x="none" y="none" z="none" />
                    <vel time="9.5" x="0" y="0" z="0" />
                    <vel time="11.2" x="0" y="0" z="0" />
                    <vel time="11.2" x="none" y="none" z="none" />
                </angularvel>
            </floating>
            <fluid mkfluid="0" mk="1" begin="1137" count="13165" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.005" units_comment="metres (m)" />
            <h value="0.0070710678119" units_comment="metres (m)" />
            <b value="224228.57143" units_comment="Pascal (Pa)" />
            <massbound value="0.025" units_comment="kg" />
            <massfluid value="0.025" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="3" mkfluidfirst="1">
            <vtkfile name="CaseMotionFloating__Actual.vtk" mk="3,23-24" mkbound="0,20-21" />
        </vtkout>
    </execution>
</case>
