<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:44">
    <casedef>
        <constantsdef>
            <gravity x="0.1" y="0" z="0" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.0075" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-0.3" y="-0.2" z="-0.2" />
                <pointmax x="0.2" y="0.2" z="0.2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <!-- Pipe -->
                    <setmkbound mk="0" />
                    <setdrawmode mode="face" />
                    <drawcylinder radius="0.17" mask="1">
                        <point x="-2" y="0" z="0" />
                        <point x="2" y="0" z="0" />
                    </drawcylinder>
                    <matrixreset />
                    <!-- Rotor -->
                    <setmkbound mk="1" />
                    <setdrawmode mode="face" />
                    <drawfilestl file="Rotor.stl" objname="Rotor">
                        <drawscale x="0.001" y="0.001" z="0.0015" />
                        <drawrotate angx="0" angy="-90" angz="0" />
                        <drawmove x="0.3" y="-0.505" z="-0.555" />
                    </drawfilestl>
                    <!-- Rotor axis -->
                    <drawcylinder radius="0.04">
                        <point x="-0.1" y="0" z="0" />
                        <point x="0.1" y="0" z="0" />
                    </drawcylinder>
                    <drawsphere radius="0.04">
                        <point x="-0.1" y="0" z="0" />
                    </drawsphere>
                    <shapeout file="" />
                    <!-- Fluid -->
                    <setmkfluid mk="0" />
                    <fillbox x="-0.2" y="0" z="0">
                        <modefill>void</modefill>
                        <point x="-2" y="-0.2" z="-0.2" />
                        <size x="4" y="0.4" z="0.4" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" relativeweight="1.0" property="pvc" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="pvc" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.01" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <bodyfloating id="rotor" mkbound="1" />
                <link_hinge idbody1="rotor">
                    <rotpoint x="0" y="0" z="0" comment="Point for rotation" />
                    <rotvector x="1" y="0" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="1" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="5" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <parameter key="XPeriodicIncZ" value="0" comment="Increase of Z with periodic BC" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 10%" />
            </simulationdomain>
        </parameters>
        <particles np="114944" nb="15564" nbf="11088" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.3" y="-0.17" z="-0.17" />
                    <posmax x="0.1875" y="0.175" z="0.175" />
                </positions>
                <fixed count="11088" id="0-11087" mkcount="1" mkvalues="10" />
                <floating count="4476" id="11088-15563" mkcount="1" mkvalues="11" />
                <fluid count="99380" id="15564-114943" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="11088" property="pvc" />
            <floating mkbound="1" mk="11" begin="11088" count="4476" property="pvc">
                <massbody value="1.88831" units_comment="kg" />
                <masspart value="0.000421875" units_comment="kg" />
                <center x="0.0026374" y="-0.000276475" z="0.000810992" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.00741972" v12="4.56173e-05" v13="4.68091e-05" />
                    <values v21="4.56173e-05" v22="0.0103242" v23="2.80532e-05" />
                    <values v31="4.68091e-05" v32="2.80532e-05" v33="0.0102899" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="15564" count="99380" />
            <properties>
                <links>
                    <link mk="10-11" property="pvc" />
                </links>
                <property name="pvc">
                    <Young_Modulus value="3000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.60" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0.1" y="0" z="0" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.0075" units_comment="metres (m)" />
            <h value="0.012990381057" units_comment="metres (m)" />
            <b value="2785.7142857" units_comment="Pascal (Pa)" />
            <massbound value="0.000421875" units_comment="kg" />
            <massfluid value="0.000421875" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseTurbine__Actual.vtk" mk="10-11" mkbound="0-1" />
        </vtkout>
    </execution>
</case>
