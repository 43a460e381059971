<?xml version="1.0" encoding="UTF-8" ?>
<!-- Case name: CaseRz_coupling -->
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:09">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="18" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.6" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.016" units_comment="metres (m)">
                <pointmin x="-4.73" y="1.00" z="-1.00" />
                <pointmax x="11.66" y="1.00" z="3.40" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | dp | bound</setshapemode>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>left|right|bottom</boxfill>
                        <point x="-3.73" y="0" z="0" />
                        <size x="14.38" y="2" z="12" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="0.10" y="1.00" z="0.10">
                        <modefill>void</modefill>
                        <point x="-3.73" y="0" z="-2" />
                        <size x="14.38" y="2" z="2.80" />
                    </fillbox>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <!--APPLICATION OF RELAXATION ZONE WAVE GENERATION USING VELOCITY DATA FROM WAVE PROPAGATION MODEL (e.g. SWASH)-->
            <relaxationzones>
                <rzwaves_external_1d>
                    <start value="0" comment="Start time (def=0)" />
                    <duration value="0" comment="Movement duration, Zero is the end of simulation (def=0)" />
                    <depth value="0.8" comment="Water depth. It is necessary for drift correction (def=0)" />
                    <swl value="0.8" comment="Still water level (free-surface). It is necessary for drift correction (def=0)" />
                    <filesvel value="Case_SWASH_8L_corr" comment="Main name of files with velocity to use" />
                    <filesvelx initial="0" count="5" comment="First file and count to use" />
                    <usevelz value="false" comment="Use velocity in Z or not (def=false)" />
                    <movedata x="-0.177585" y="1" z="0.8" comment="Movement of data in CSV files" />
                    <dpz valuedp="1" comment="Distance between key points in Z (def=2)" />
                    <smooth value="10" comment="Smooth motion level (def=0)" />
                    <center x="-0.088793" y="1" z="0" comment="Central point of application" />
                    <width value="0.177585" comment="Width for generation" />
                    <coefdir x="1" y="0" z="0" comment="Coefficients for each direction (default=(1,0,0))" />
                    <coefdt value="1000" comment="Multiplies by dt value in the calculation (using 0 is not applied) (default=1000)" />
                    <function psi="0.9" beta="0.9" comment="Coefficients in funtion for velocity (def. psi=0.9, beta=1)" />
                    <driftcorrection value="0.1" comment="Coefficient of drift correction applied in velocity X. 0:Disabled, 1:Full correction (def=0)" />
                    <driftinitialramp value="8" comment="Ignore waves from external data in initial seconds (def=0)" />
                </rzwaves_external_1d>
            </relaxationzones>
            <!--PASSIVE ABSORPTION (i.e. DAMPING AREA) BEFORE THE RZ -->
            <damping>
                <dampingzone>
                    <limitmin x="-1.953439" y="0" z="0" comment="Location where minimum reduction is applied" />
                    <limitmax x="-3.729292" y="0" z="0" comment="Location where maximum reduction is applied" />
                    <overlimit value="1" comment="The scope of maximum reduction over limitmax (def=0)" />
                    <redumax value="20" comment="Maximum reduction in location limitmax (def=10)" />
                    <factorxyz x="1" y="1" z="1" comment="Application factor in components (def x=1,y=1,z=1)" />
                </dampingzone>
                <!--PASSIVE ABSORPTION (i.e. DAMPING AREA) AT THE END OF THE DOMAIN -->
                <dampingzone>
                    <limitmin x="7.103413" y="0" z="0" comment="Location where minimum reduction is applied" />
                    <limitmax x="10.655120" y="0" z="0" comment="Location where maximum reduction is applied" />
                    <overlimit value="1" comment="The scope of maximum reduction over limitmax (def=0)" />
                    <redumax value="10" comment="Maximum reduction in location limitmax (def=10)" />
                    <factorxyz x="1" y="1" z="1" comment="Application factor in components (def x=1,y=1,z=1)" />
                </dampingzone>
            </damping>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="1" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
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
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="20.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
        <particles np="44377" nb="1321" nbf="1321" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-3.722" y="1" z="0.008" />
                    <posmax x="10.646" y="1" z="3.384" />
                </positions>
                <fixed count="1321" id="0-1320" mkcount="1" mkvalues="10" />
                <fluid count="43056" id="1321-44376" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="1321" />
            <fluid mkfluid="0" mk="1" begin="1321" count="43056" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="1" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.016" units_comment="metres (m)" />
            <h value="0.036203867197" units_comment="metres (m)" />
            <b value="341455.26857" units_comment="Pascal (Pa)" />
            <massbound value="0.256" units_comment="kg" />
            <massfluid value="0.256" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseRZ_Coupling__Dp.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseRZ_Coupling__Actual.vtk" mk="10" mkbound="0" />
        </vtkout>
    </execution>
</case>
