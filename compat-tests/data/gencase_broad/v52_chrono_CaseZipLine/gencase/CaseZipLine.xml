<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:16">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0.8" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.3" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.04" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-0.5" y="-1.5" z="-10.0" />
                <pointmax x="11.2" y="1.5" z="0.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Domain -->
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>all^top</boxfill>
                        <point x="-1.0" y="-2.0" z="-10" />
                        <size x="12.0" y="4.0" z="5.0" />
                    </drawbox>
                    <matrixreset />
                    <!-- Rope -->
                    <setmkbound mk="0" />
                    <drawline>
                        <point x="0" y="-0.2" z="-0.6" />
                        <point x="11" y="-0.2" z="-9" />
                    </drawline>
                    <!-- Ragdoll parts -->
                    <setmkbound mk="2" />
                    <drawfilestl file="ragdoll/head.stl">
                        <drawmove x="0" y="0" z="0.03" />
                    </drawfilestl>
                    <setmkbound mk="3" />
                    <drawfilestl file="ragdoll/body.stl" />
                    <setmkbound mk="4" />
                    <drawfilestl file="ragdoll/arm_left.stl">
                        <drawmove x="0" y="-0.03" z="0" />
                    </drawfilestl>
                    <setmkbound mk="5" />
                    <drawfilestl file="ragdoll/arm_right.stl">
                        <drawmove x="0" y="0.03" z="0" />
                    </drawfilestl>
                    <setmkbound mk="6" />
                    <drawfilestl file="ragdoll/forearm_left.stl">
                        <drawmove x="0" y="-0.03" z="0" />
                    </drawfilestl>
                    <setmkbound mk="7" />
                    <drawfilestl file="ragdoll/forearm_right.stl">
                        <drawmove x="0" y="0.03" z="0" />
                    </drawfilestl>
                    <setmkbound mk="8" />
                    <drawfilestl file="ragdoll/leg_left.stl">
                        <drawmove x="0" y="0" z="-0.03" />
                    </drawfilestl>
                    <setmkbound mk="9" />
                    <drawfilestl file="ragdoll/leg_right.stl">
                        <drawmove x="0" y="0" z="-0.03" />
                    </drawfilestl>
                    <setmkbound mk="10" />
                    <drawfilestl file="ragdoll/calf_left.stl">
                        <drawmove x="0" y="0" z="-0.06" />
                    </drawfilestl>
                    <setmkbound mk="11" />
                    <drawfilestl file="ragdoll/calf_right.stl">
                        <drawmove x="0" y="0" z="-0.06" />
                    </drawfilestl>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="2-20" rhopbody="1.0" property="soft-wood" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="1" property="steel" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono datadir=".">
                <_savedata value="0.02" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfixed id="domain" mkbound="1" modelfile="AutoActual" modelnormal="invert" />
                <bodyfloating id="head" mkbound="2" modelfile="AutoActual" />
                <bodyfloating id="body" mkbound="3" modelfile="AutoActual" />
                <bodyfloating id="arm_left" mkbound="4" modelfile="AutoActual" />
                <bodyfloating id="arm_right" mkbound="5" modelfile="AutoActual" />
                <bodyfloating id="forearm_left" mkbound="6" modelfile="AutoActual" />
                <bodyfloating id="forearm_right" mkbound="7" modelfile="AutoActual" />
                <bodyfloating id="leg_left" mkbound="8" modelfile="AutoActual" />
                <bodyfloating id="leg_right" mkbound="9" modelfile="AutoActual" />
                <bodyfloating id="calf_left" mkbound="10" modelfile="AutoActual" />
                <bodyfloating id="calf_right" mkbound="11" modelfile="AutoActual" />
                <!-- Elbows -->
                <link_hinge idbody1="arm_left" idbody2="forearm_left">
                    <rotpoint x="0" y="-0.18" z="-0.381" comment="Point for rotation" />
                    <rotvector x="1" y="0" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="arm_right" idbody2="forearm_right">
                    <rotpoint x="0" y="0.18" z="-0.381" comment="Point for rotation" />
                    <rotvector x="1" y="0" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <!-- Knees -->
                <link_hinge idbody1="leg_left" idbody2="calf_left">
                    <rotpoint x="0" y="-0.055" z="-0.837" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="leg_right" idbody2="calf_right">
                    <rotpoint x="0" y="0.055" z="-0.837" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <!-- Neck -->
                <link_spheric idbody1="head" idbody2="body">
                    <rotpoint x="0" y="0" z="-0.125" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <!-- Shoulders -->
                <link_spheric idbody1="body" idbody2="arm_left">
                    <rotpoint x="0" y="-0.136" z="-0.17" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="body" idbody2="arm_right">
                    <rotpoint x="0" y="0.136" z="-0.17" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <!-- Hips -->
                <link_spheric idbody1="body" idbody2="leg_left">
                    <rotpoint x="0" y="-0.055" z="-0.532" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="body" idbody2="leg_right">
                    <rotpoint x="0" y="0.055" z="-0.532" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <!-- Rope -->
                <link_pointline idbody1="forearm_left">
                    <slidingvector x="11" y="0" z="-8.4" comment="Vector direction for sliding axis" />
                    <rotpoint x="0" y="-0.2" z="-0.6" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_pointline>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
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
            <parameter key="TimeMax" value="3.5" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 10%" />
            </simulationdomain>
        </parameters>
        <particles np="32142" nb="32142" nbf="31464" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.5" y="-1.5" z="-10" />
                    <posmax x="11.02" y="1.46" z="0.12" />
                </positions>
                <fixed count="31464" id="0-31463" mkcount="2" mkvalues="10-11" />
                <floating count="678" id="31464-32141" mkcount="10" mkvalues="12-21" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="415" />
            <fixed mkbound="1" mk="11" begin="415" count="31049" property="steel" />
            <floating mkbound="2" mk="12" begin="31464" count="111" property="soft-wood">
                <massbody value="0.007104" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="-0.000540541" y="0.00342342" z="0.0205405" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="5.80267e-05" v12="-1.36995e-06" v13="1.50832e-06" />
                    <values v21="-1.36995e-06" v22="5.72886e-05" v23="-6.36541e-08" />
                    <values v31="1.50832e-06" v32="-6.36541e-08" v33="5.67979e-05" />
                </inertia>
            </floating>
            <floating mkbound="3" mk="13" begin="31575" count="204" property="soft-wood">
                <massbody value="0.013056" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="0.00411765" y="-0.00156863" z="-0.313529" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000287575" v12="1.08213e-05" v13="6.64546e-06" />
                    <values v21="1.08213e-05" v22="0.000214886" v23="1.74291e-05" />
                    <values v31="6.64546e-06" v32="1.74291e-05" v33="0.000123651" />
                </inertia>
            </floating>
            <floating mkbound="4" mk="14" begin="31779" count="35" property="soft-wood">
                <massbody value="0.00224" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="0.000571429" y="-0.217714" z="-0.256" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.29317e-05" v12="1.05326e-07" v13="1.8432e-07" />
                    <values v21="1.05326e-07" v22="1.15858e-05" v23="2.048e-08" />
                    <values v31="1.8432e-07" v32="2.048e-08" v33="3.13637e-06" />
                </inertia>
            </floating>
            <floating mkbound="5" mk="15" begin="31814" count="47" property="soft-wood">
                <massbody value="0.003008" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="-0.0114894" y="0.219149" z="-0.251064" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.94952e-05" v12="-1.24187e-07" v13="1.55997e-06" />
                    <values v21="-1.24187e-07" v22="1.91771e-05" v23="1.15472e-06" />
                    <values v31="1.55997e-06" v32="1.15472e-06" v33="5.61675e-06" />
                </inertia>
            </floating>
            <floating mkbound="6" mk="16" begin="31861" count="32" property="soft-wood">
                <massbody value="0.002048" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="-0.00125" y="-0.21" z="-0.51625" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.35904e-05" v12="-2.304e-07" v13="1.44e-07" />
                    <values v21="-2.304e-07" v22="1.2768e-05" v23="9.984e-07" />
                    <values v31="1.44e-07" v32="9.984e-07" v33="2.4544e-06" />
                </inertia>
            </floating>
            <floating mkbound="7" mk="17" begin="31893" count="26" property="soft-wood">
                <massbody value="0.001664" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="0" y="0.210769" z="-0.492308" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="7.79815e-06" v12="-2.048e-07" v13="-3.072e-07" />
                    <values v21="-2.048e-07" v22="7.17194e-06" v23="1.89046e-07" />
                    <values v31="-3.072e-07" v32="1.89046e-07" v33="1.95742e-06" />
                </inertia>
            </floating>
            <floating mkbound="8" mk="18" begin="31919" count="69" property="soft-wood">
                <massbody value="0.004416" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="0.000289855" y="-0.0617391" z="-0.712464" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="3.51662e-05" v12="-1.38463e-06" v13="8.80046e-07" />
                    <values v21="-1.38463e-06" v22="3.8072e-05" v23="1.78532e-06" />
                    <values v31="8.80046e-07" v32="1.78532e-06" v33="1.16855e-05" />
                </inertia>
            </floating>
            <floating mkbound="9" mk="19" begin="31988" count="71" property="soft-wood">
                <massbody value="0.004544" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="0.00140845" y="0.0532394" z="-0.712113" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="3.55544e-05" v12="-3.50468e-07" v13="-5.63921e-07" />
                    <values v21="-3.50468e-07" v22="3.87995e-05" v23="5.76901e-07" />
                    <values v31="-5.63921e-07" v32="5.76901e-07" v33="1.18409e-05" />
                </inertia>
            </floating>
            <floating mkbound="10" mk="20" begin="32059" count="40" property="soft-wood">
                <massbody value="0.00256" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="-0.001" y="-0.058" z="-1.04" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.80122e-05" v12="-1.0752e-07" v13="-8.88178e-22" />
                    <values v21="-1.0752e-07" v22="1.63814e-05" v23="2.10942e-21" />
                    <values v31="-8.88178e-22" v32="2.10942e-21" v33="3.6736e-06" />
                </inertia>
            </floating>
            <floating mkbound="11" mk="21" begin="32099" count="43" property="soft-wood">
                <massbody value="0.002752" units_comment="kg" />
                <masspart value="0.064" units_comment="kg" />
                <center x="0.00697674" y="0.06" z="-1.02605" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.79986e-05" v12="-2.048e-07" v13="-5.00093e-07" />
                    <values v21="-2.048e-07" v22="1.75318e-05" v23="5.55112e-23" />
                    <values v31="-5.00093e-07" v32="5.55112e-23" v33="4.44845e-06" />
                </inertia>
            </floating>
            <properties>
                <links>
                    <link mk="11" property="steel" />
                    <link mk="12-21" property="soft-wood" />
                </links>
                <property name="soft-wood">
                    <Young_Modulus value="70000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.10" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.50" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.75" comment="Kinetic friction coefficient" />
                </property>
                <property name="steel">
                    <Young_Modulus value="210000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.80" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.04" units_comment="metres (m)" />
            <h value="0.090066641994" units_comment="metres (m)" />
            <b value="448457.14286" units_comment="Pascal (Pa)" />
            <massbound value="0.064" units_comment="kg" />
            <massfluid value="0.064" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseZipLine__Dp.vtk" mk="10-21" mkbound="0-11" />
            <vtkfile name="CaseZipLine__Actual.vtk" mk="10-21" mkbound="0-11" />
        </vtkout>
    </execution>
</case>
